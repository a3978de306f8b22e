#include "study/case_store.hpp"

#include <signal.h>
#include <sys/stat.h>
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

// Whether the runner a lock file names still works on its case (for runners that do not hold
// the lock where this process can see it: on another host, or of an earlier spreadsim).
bool named_runner_live(const fs::path& lock_file, bool self_counts) {
  std::ifstream lock(lock_file);
  long pid = 0;
  std::string host;
  if (!(lock >> pid)) return false;
  lock >> host;  // locks without a host are this machine's
  if (host.empty() || host == host_name())
    return process_alive(pid) && (self_counts || pid != ::getpid());
  std::error_code error;
  const auto touched = fs::last_write_time(lock_file, error);
  return !error && fs::file_time_type::clock::now() - touched < lock_expiry;
}

bool lock_live(const fs::path& lock_file) {
  return io::lock_held(lock_file) || named_runner_live(lock_file, true);
}

// Whether `lock` holds the file that now has the name `file` (not one removed meanwhile).
bool holds_named_file(const io::FolderLock& lock, const fs::path& file) {
  struct stat held {
  }, named{};
  return ::fstat(lock.descriptor(), &held) == 0 && ::stat(file.c_str(), &named) == 0 &&
         held.st_dev == named.st_dev && held.st_ino == named.st_ino;
}

}  // namespace

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "localhost";
  return name;
}

std::string to_string(CaseState state) {
  switch (state) {
    case CaseState::running:
      return "running";
    case CaseState::partial:
      return "partial";
    case CaseState::done:
      return "done";
    case CaseState::failed:
      return "failed";
    default:
      return "pending";
  }
}

CaseStore::CaseStore(fs::path study_folder)
    : folder_(std::move(study_folder)), cases_(folder_ / "cases") {}

void CaseStore::record_failure(const StudyCase& c, const std::string& why) const {
  fs::create_directories(cases_);
  std::ofstream(failure_file(c)) << why;
}

bool CaseStore::has_checkpoint(const StudyCase& c) const {
  return io::has_checkpoint(partial_folder(c));
}

CaseState CaseStore::state(const StudyCase& c) const {
  if (fs::exists(run_folder(c) / "metrics.json")) return CaseState::done;
  if (lock_live(lock_file(c))) return CaseState::running;
  if (fs::exists(failure_file(c))) return CaseState::failed;
  if (has_checkpoint(c)) return CaseState::partial;
  return CaseState::pending;
}

CaseClaim::CaseClaim(fs::path lock_file, io::FolderLock lock)
    : lock_file_(std::move(lock_file)), lock_(std::move(lock)) {}

CaseClaim::CaseClaim(CaseClaim&& other) noexcept
    : lock_file_(std::move(other.lock_file_)), lock_(std::move(other.lock_)) {
  other.lock_.reset();
}

CaseClaim::~CaseClaim() {
  if (!lock_) return;  // moved from
  std::error_code ignored;
  fs::remove(lock_file_, ignored);  // while still locked: a runner waiting on it sees it gone
}

std::optional<CaseClaim> CaseStore::claim(const StudyCase& c) const {
  const fs::path file = lock_file(c);
  fs::create_directories(cases_);  // the first claim makes the study's folder
  for (int attempt = 0; attempt < 3 && state(c) != CaseState::done; ++attempt) {
    std::ofstream(file, std::ios::app).flush();  // exists, contents kept
    std::optional<io::FolderLock> lock = io::FolderLock::try_take(file);
    if (!lock) return std::nullopt;
    if (!holds_named_file(*lock, file)) continue;  // given back between the open and the lock
    if (named_runner_live(file, false)) return std::nullopt;
    CaseClaim claim(file, std::move(*lock));
    if (state(c) == CaseState::done) return std::nullopt;  // the claim's end removes the lock file
    std::ofstream(file, std::ios::trunc) << ::getpid() << " " << host_name() << "\n";
    return claim;
  }
  return std::nullopt;
}

void CaseStore::refresh(const StudyCase& c) const {
  std::error_code ignored;  // a lock removed meanwhile needs no heartbeat
  fs::last_write_time(lock_file(c), fs::file_time_type::clock::now(), ignored);
}

}  // namespace spreadsim::study
