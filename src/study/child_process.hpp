#pragma once
// Child processes of a study runner: `spreadsim run` or `spreadsim prepare` with their output in a
// log file, ending with the process that started them.
#include <filesystem>
#include <string>
#include <vector>

namespace spreadsim::study {

// Starts `args` (the program first) with stdout and stderr going to `log`; returns its pid.
int spawn_child(const std::vector<std::string>& args, const std::filesystem::path& log);
// "exit status N" or "killed by signal N", from a waitpid status.
std::string describe_exit(int status);
// The last 2,000 characters of a file (a failed child's log).
std::string tail_of(const std::filesystem::path& file);

}  // namespace spreadsim::study
