#include "study/case_store.hpp"

#include <signal.h>

#include <fstream>

namespace spreadsim::study {
namespace fs = std::filesystem;

std::string to_string(CaseState state) {
  switch (state) {
    case CaseState::running: return "running";
    case CaseState::partial: return "partial";
    case CaseState::done: return "done";
    case CaseState::failed: return "failed";
    default: return "pending";
  }
}

CaseStore::CaseStore(fs::path study_folder) : folder_(std::move(study_folder)), cases_(folder_ / "cases") {
  fs::create_directories(cases_);
}

CaseState CaseStore::state(const StudyCase& c) const {
  if (fs::exists(run_folder(c) / "metrics.json")) return CaseState::done;
  if (std::ifstream lock(lock_file(c)); lock) {
    long pid = 0;
    if (lock >> pid && pid > 0 && ::kill(static_cast<pid_t>(pid), 0) == 0) return CaseState::running;
  }
  if (fs::exists(failure_file(c))) return CaseState::failed;
  if (fs::exists(partial_folder(c) / "checkpoint.bin")) return CaseState::partial;
  return CaseState::pending;
}

}  // namespace spreadsim::study
