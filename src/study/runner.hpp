#pragma once
// Runs the cases of a study: this process starts up to `workers` cases at once and, in an MPI
// run, hands cases out to the other ranks as they ask for them (rank 0 is the dispatcher). Cases
// already done are skipped, unfinished spreading runs continue from their checkpoint, and every
// case handed out is locked in the study folder until its result is back.
#include <optional>
#include <vector>

#include "study/case_store.hpp"
#include "study/runner_settings.hpp"

namespace spreadsim::study {

struct RunnerReport {
  std::size_t ran = 0, failed = 0, skipped = 0;
  std::size_t stopped =
      0;  // stopped by a signal with their checkpoint: the next run continues them
};

// Processes elsewhere that run cases for the dispatcher (the other ranks of an MPI run). A
// worker says it is ready for a case, is given one (or told to stop), and reports each case's end.
class RemoteWorkers {
 public:
  struct Message {
    enum class Kind { ready, finished } kind;
    int worker = 0;
    std::size_t position = 0;  // finished: which case
    bool ok = false;           // finished: whether it succeeded
  };
  virtual ~RemoteWorkers() = default;
  virtual int count() const = 0;
  virtual std::optional<Message> poll() = 0;  // a message if one has arrived
  virtual void assign(int worker, std::size_t position, bool resume) = 0;
  virtual void stop(int worker) = 0;
};

RunnerReport run_cases(const StudyPlan& plan, const std::vector<StudyCase>& cases,
                       const CaseStore& store, const RunnerSettings& settings,
                       RemoteWorkers* remote = nullptr);

}  // namespace spreadsim::study
