#pragma once
// End-to-end tests of the spreadsim binary: a scratch folder, a command run with its output
// captured there, and the particle state most of them start from.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "scratch_folder.hpp"

namespace spreadsim::test {

class CliTest : public ScratchFolderTest {
 protected:
  // Simple cubic monolayer of 25 um spheres over 1 x 0.5 mm, touching the substrate at z = 0.
  std::filesystem::path write_lattice() const {
    const std::filesystem::path file = dir_ / "lattice.csv";
    std::ofstream out(file);
    out << "id,x,y,z,diameter\n";
    const double d = 25e-6;
    int id = 0;
    for (int j = 0; j < 20; ++j)
      for (int i = 0; i < 40; ++i)
        out << ++id << "," << (i + 0.5) * d << "," << (j + 0.5) * d << "," << 0.5 * d << "," << d
            << "\n";
    return file;
  }

  // Runs `spreadsim arguments`, stdout and stderr into the folder; returns the exit status (-1
  // when it did not exit).
  int run(const std::string& arguments) const {
    const std::string command = std::string(SPREADSIM_BINARY) + " " + arguments + " >" +
                                (dir_ / "stdout.txt").string() + " 2>" +
                                (dir_ / "stderr.txt").string();
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string stdout_text() const { return text_of(dir_ / "stdout.txt"); }
  std::string stderr_text() const { return text_of(dir_ / "stderr.txt"); }

  static std::string text_of(const std::filesystem::path& file) {
    std::ifstream in(file);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
};

}  // namespace spreadsim::test
