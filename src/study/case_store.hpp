#pragma once
// Where a study keeps its cases and what state each is in, read from the folder alone, so that a
// study killed at any moment (kill -9 included) is picked up again without losing or repeating a
// finished case: OUT/cases/case_NNNN/ appears only when the case is complete (its run folder is
// renamed into place), case_NNNN.partial/ holds an unfinished spreading run and its checkpoint,
// case_NNNN.running names the runner that handed the case out (pid and host), case_NNNN.failed
// the error of a failed one.
//
// A lock is live while its runner is: the runner holds it locked (flock) for as long as it works
// the case, so that two runners on one study (two `spreadsim study` processes, or a study and an
// MPI run) never take the same case; a runner on another host that the lock cannot exclude (a
// study folder shared by the machines of an MPI run) is judged by the lock's heartbeat, which
// the runner refreshes every `lock_heartbeat` and which goes stale after `lock_expiry`.
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/folder_lock.hpp"
#include "study/study_plan.hpp"

namespace spreadsim::study {

enum class CaseState { pending, running, partial, done, failed };
std::string to_string(CaseState state);

inline constexpr std::chrono::seconds lock_heartbeat{30};
inline constexpr std::chrono::seconds lock_expiry{120};

// This machine's name as the locks record it.
std::string host_name();

// A case taken by this process: its lock file, held locked, removed when the claim ends.
class CaseClaim {
 public:
  CaseClaim(std::filesystem::path lock_file, io::FolderLock lock);
  CaseClaim(CaseClaim&& other) noexcept;
  CaseClaim& operator=(CaseClaim&&) = delete;
  ~CaseClaim();

 private:
  std::filesystem::path lock_file_;
  std::optional<io::FolderLock> lock_;
};

class CaseStore {
 public:
  // Reads only: the folder is made by the first claim (a --check or --status writes nothing).
  explicit CaseStore(std::filesystem::path study_folder);
  CaseState state(const StudyCase& c) const;
  std::filesystem::path run_folder(const StudyCase& c) const { return cases_ / c.name; }
  std::filesystem::path partial_folder(const StudyCase& c) const {
    return cases_ / (c.name + ".partial");
  }
  std::filesystem::path lock_file(const StudyCase& c) const {
    return cases_ / (c.name + ".running");
  }
  std::filesystem::path failure_file(const StudyCase& c) const {
    return cases_ / (c.name + ".failed");
  }
  std::filesystem::path log_file(const StudyCase& c) const { return cases_ / (c.name + ".log"); }
  // Writes the case's .failed file (its `why`), making the study's folder if no claim has.
  void record_failure(const StudyCase& c, const std::string& why) const;
  // Whether the case's unfinished run can be continued (a failed one too).
  bool has_checkpoint(const StudyCase& c) const;
  const std::filesystem::path& folder() const { return folder_; }

  // The calling process takes the case (locks and writes its lock file), or gets nothing when
  // another runner holds it or it is done; the claim gives the case back when it ends.
  std::optional<CaseClaim> claim(const StudyCase& c) const;
  // Refreshes the heartbeat of a case this process holds.
  void refresh(const StudyCase& c) const;

 private:
  std::filesystem::path folder_, cases_;
};

}  // namespace spreadsim::study
