#pragma once
// Runs the cases of a study on this machine: up to `workers` cases at once, each a `spreadsim
// run` child process with its own threads, so that a crashing case cannot take the others down.
// Cases already done are skipped, unfinished spreading runs continue from their checkpoint, and
// children end with the runner (a killed runner leaves checkpoints, not orphans).
#include <ostream>
#include <vector>

#include "study/case_store.hpp"

namespace spreadsim::study {

struct RunnerSettings {
  std::filesystem::path program;  // the spreadsim executable that runs each case
  int workers = 1;
  int threads_per_case = 1;
  bool retry_failed = false;
  std::ostream* progress = nullptr;
};

struct RunnerReport {
  std::size_t ran = 0, failed = 0, skipped = 0;
};

RunnerReport run_cases(const StudyPlan& plan, const std::vector<StudyCase>& cases, const CaseStore& store,
                       const RunnerSettings& settings);

}  // namespace spreadsim::study
