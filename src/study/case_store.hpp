#pragma once
// Where a study keeps its cases and what state each is in, read from the folder alone, so that a
// study killed at any moment (kill -9 included) is picked up again without losing or repeating a
// finished case: OUT/cases/case_NNNN/ appears only when the case is complete (its run folder is
// renamed into place), case_NNNN.partial/ holds an unfinished spreading run and its checkpoint,
// case_NNNN.running names the runner that handed the case out (pid and host), case_NNNN.failed
// the error of a failed one.
//
// A lock is live while its runner is: on the runner's own host that is a process check; from
// another host (a study folder shared by the machines of an MPI run) it is the lock's heartbeat,
// which the runner refreshes every `lock_heartbeat` and which goes stale after `lock_expiry`.
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "study/study_plan.hpp"

namespace spreadsim::study {

enum class CaseState { pending, running, partial, done, failed };
std::string to_string(CaseState state);

inline constexpr std::chrono::seconds lock_heartbeat{30};
inline constexpr std::chrono::seconds lock_expiry{120};

// This machine's name as the locks record it.
std::string host_name();

class CaseStore {
 public:
  explicit CaseStore(std::filesystem::path study_folder);
  CaseState state(const StudyCase& c) const;
  std::filesystem::path run_folder(const StudyCase& c) const { return cases_ / c.name; }
  std::filesystem::path partial_folder(const StudyCase& c) const { return cases_ / (c.name + ".partial"); }
  std::filesystem::path lock_file(const StudyCase& c) const { return cases_ / (c.name + ".running"); }
  std::filesystem::path failure_file(const StudyCase& c) const { return cases_ / (c.name + ".failed"); }
  std::filesystem::path log_file(const StudyCase& c) const { return cases_ / (c.name + ".log"); }
  // Whether the case's unfinished run can be continued (a failed one too).
  bool has_checkpoint(const StudyCase& c) const;
  const std::filesystem::path& folder() const { return folder_; }

  // The calling process takes the case (writes its lock), refreshes its heartbeat, gives it back.
  void claim(const StudyCase& c) const;
  void refresh(const StudyCase& c) const;
  void release(const StudyCase& c) const;

 private:
  std::filesystem::path folder_, cases_;
};

}  // namespace spreadsim::study
