#pragma once
// The cases one process runs at once, each a `spreadsim run` child process with its own threads,
// so that a crashing case cannot take the others down. Children end with the process that
// started them (a killed runner leaves checkpoints, not orphans). A failed case gets its
// `.failed` file: exit status and the tail of its log.
#include <cstddef>
#include <map>
#include <optional>
#include <vector>

#include "study/case_store.hpp"
#include "study/runner_settings.hpp"

namespace spreadsim::study {

struct FinishedCase {
  std::size_t position = 0;  // in the study's case list
  bool ok = false;
  bool stopped = false;  // by SIGINT or SIGTERM, after writing its checkpoint: not a failure
};

class CasePool {
 public:
  CasePool(const StudyPlan& plan, const std::vector<StudyCase>& cases, const CaseStore& store,
           const RunnerSettings& settings);
  ~CasePool();  // stops the cases still running (an error unwinding the runner)
  CasePool(const CasePool&) = delete;
  CasePool& operator=(const CasePool&) = delete;

  bool full() const { return static_cast<int>(running_.size()) >= settings_.workers; }
  bool empty() const { return running_.empty(); }

  // Starts the case at `position`: fresh, or (`resume`) from its checkpoint.
  void start(std::size_t position, bool resume);
  // A case that has ended, if any; `wait` blocks until one does.
  std::optional<FinishedCase> reap(bool wait);

 private:
  const StudyPlan& plan_;
  const std::vector<StudyCase>& cases_;
  const CaseStore& store_;
  const RunnerSettings& settings_;
  std::map<int, std::size_t> running_;  // child pid -> case position
};

}  // namespace spreadsim::study
