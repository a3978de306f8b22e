#include "plot_script.hpp"

#include <cstdlib>
#include <iostream>

#include "core/data_dir.hpp"

namespace spreadsim::cli {

void run_plot_script(const std::string& script, const std::string& arguments,
                     const std::filesystem::path& folder, const std::string& who) {
  const std::string path = (data_dir() / "tools" / script).string();
  // Debian's interpreter is the one python3-matplotlib installs into; fall back to PATH.
  const std::string python =
      std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string command = python + " '" + path + "' " + arguments +
                              (arguments.empty() ? "" : " ") + "'" + folder.string() +
                              "' >/dev/null 2>&1";
  if (std::system(command.c_str()) != 0)
    std::cerr << "spreadsim " << who << ": plots skipped (needs python3-matplotlib): " << path
              << "\n";
}

}  // namespace spreadsim::cli
