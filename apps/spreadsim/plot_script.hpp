#pragma once
// Runs one of the repository's matplotlib scripts (tools/*.py). Plots are a convenience: when
// Debian's python3-matplotlib is missing the command says so on stderr and carries on.
#include <filesystem>
#include <string>

namespace spreadsim::cli {

// Runs `python3 tools/<script> <arguments...> <folder>`; `who` prefixes the warning.
void run_plot_script(const std::string& script, const std::string& arguments,
                     const std::filesystem::path& folder, const std::string& who);

}  // namespace spreadsim::cli
