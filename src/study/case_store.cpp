#include "study/case_store.hpp"

#include <signal.h>
#include <unistd.h>

#include <fstream>

#include "io/checkpoint.hpp"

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

// Whether the runner named by a lock still works on its case.
bool lock_live(const fs::path& lock_file) {
  std::ifstream lock(lock_file);
  long pid = 0;
  std::string host;
  if (!(lock >> pid)) return false;
  lock >> host;  // locks without a host are this machine's
  if (host.empty() || host == host_name()) return process_alive(pid);
  std::error_code error;
  const auto touched = fs::last_write_time(lock_file, error);
  return !error && fs::file_time_type::clock::now() - touched < lock_expiry;
}

}  // namespace

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "localhost";
  return name;
}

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

bool CaseStore::has_checkpoint(const StudyCase& c) const { return io::has_checkpoint(partial_folder(c)); }

CaseState CaseStore::state(const StudyCase& c) const {
  if (fs::exists(run_folder(c) / "metrics.json")) return CaseState::done;
  if (lock_live(lock_file(c))) return CaseState::running;
  if (fs::exists(failure_file(c))) return CaseState::failed;
  if (has_checkpoint(c)) return CaseState::partial;
  return CaseState::pending;
}

void CaseStore::claim(const StudyCase& c) const {
  std::ofstream(lock_file(c)) << ::getpid() << " " << host_name() << "\n";
}

void CaseStore::refresh(const StudyCase& c) const {
  std::error_code ignored;  // a lock removed meanwhile needs no heartbeat
  fs::last_write_time(lock_file(c), fs::file_time_type::clock::now(), ignored);
}

void CaseStore::release(const StudyCase& c) const { fs::remove(lock_file(c)); }

}  // namespace spreadsim::study
