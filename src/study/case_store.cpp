#include "study/case_store.hpp"

#include <signal.h>

#include <fstream>

namespace spreadsim::study {
namespace fs = std::filesystem;
namespace {

// Alive and not a zombie: a killed runner's child may linger unreaped where nothing reaps
// orphans (containers).
bool process_alive(long pid) {
  if (pid <= 0 || ::kill(static_cast<pid_t>(pid), 0) != 0) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const auto paren = text.rfind(')');
  return paren == std::string::npos || paren + 2 >= text.size() || text[paren + 2] != 'Z';
}

}  // namespace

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
    if (lock >> pid && process_alive(pid)) return CaseState::running;
  }
  if (fs::exists(failure_file(c))) return CaseState::failed;
  if (fs::exists(partial_folder(c) / "checkpoint.bin")) return CaseState::partial;
  return CaseState::pending;
}

}  // namespace spreadsim::study
