#pragma once
// How a study runs its cases.
#include <cstddef>
#include <filesystem>
#include <map>
#include <ostream>

namespace spreadsim::study {

struct RunnerSettings {
  std::filesystem::path program;  // the spreadsim executable that runs each case
  int workers = 1;                // cases this process runs at once
  int threads_per_case = 1;
  bool retry_failed = false;
  std::ostream* progress = nullptr;
  // Cases (by StudyCase::index) that start from a shared preparation, and its folder.
  std::map<std::size_t, std::filesystem::path> preparation_of;
};

}  // namespace spreadsim::study
