#include "io/run_folder.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>

#include <string>

#include "core/error.hpp"

namespace spreadsim::io {

namespace fs = std::filesystem;

namespace {

// `.NAME.incomplete-PID` folders of NAME whose process is gone (killed before it could clean up).
void remove_abandoned_temporaries(const fs::path& parent, const std::string& name) {
  const std::string prefix = "." + name + ".incomplete-";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    const std::string entry_name = entry.path().filename().string();
    if (!entry_name.starts_with(prefix)) continue;
    const long pid = std::strtol(entry_name.c_str() + prefix.size(), nullptr, 10);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
      fs::remove_all(entry.path(), ec);
  }
}

}  // namespace

RunFolder::RunFolder(fs::path destination) : destination_(fs::absolute(std::move(destination))) {
  if (destination_.filename().empty()) destination_ = destination_.parent_path();
  const fs::path parent = destination_.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw Error(parent.string() + ": cannot create folder: " + ec.message());
  remove_abandoned_temporaries(parent, destination_.filename().string());
  temporary_ = parent / ("." + destination_.filename().string() + ".incomplete-" +
                         std::to_string(::getpid()));
  fs::remove_all(temporary_, ec);
  fs::create_directory(temporary_, ec);
  if (ec) throw Error(temporary_.string() + ": cannot create folder: " + ec.message());
}

namespace {
constexpr const char* partial_suffix = ".partial";
}

RunFolder::RunFolder(fs::path destination, Resumable, bool continue_existing)
    : destination_(fs::absolute(std::move(destination))), keep_on_failure_(true) {
  if (destination_.filename().empty()) destination_ = destination_.parent_path();
  temporary_ = destination_.parent_path() / (destination_.filename().string() + partial_suffix);
  std::error_code ec;
  if (continue_existing) {
    if (!fs::is_directory(temporary_))
      throw Error(temporary_.string() + ": no unfinished run to continue");
    lock_ = FolderLock::take(temporary_);
    return;
  }
  fs::create_directories(destination_.parent_path(), ec);
  if (fs::is_directory(temporary_)) {
    const FolderLock old = FolderLock::take(temporary_);  // not cleared under a live run
    fs::remove_all(temporary_, ec);
  }
  fs::create_directory(temporary_, ec);
  if (ec) throw Error(temporary_.string() + ": cannot create folder: " + ec.message());
  lock_ = FolderLock::take(temporary_);
}

RunFolder RunFolder::resumable(fs::path destination, bool continue_existing) {
  return RunFolder(std::move(destination), Resumable{}, continue_existing);
}

fs::path RunFolder::destination_of_partial(const fs::path& partial) {
  fs::path folder = fs::absolute(partial);
  if (folder.filename().empty()) folder = folder.parent_path();
  const std::string name = folder.filename().string();
  const std::string suffix = partial_suffix;
  if (name.size() > suffix.size() && name.ends_with(suffix))
    return folder.parent_path() / name.substr(0, name.size() - suffix.size());
  return folder;  // the destination itself was named
}

RunFolder::RunFolder(RunFolder&& other) noexcept
    : destination_(std::move(other.destination_)),
      temporary_(std::move(other.temporary_)),
      committed_(other.committed_),
      keep_on_failure_(other.keep_on_failure_),
      lock_(std::move(other.lock_)) {
  other.committed_ = true;  // the moved-from folder owns nothing
}

RunFolder::~RunFolder() {
  if (committed_ || keep_on_failure_) return;
  std::error_code ec;
  fs::remove_all(temporary_, ec);
}

void RunFolder::discard() {
  std::error_code ec;
  fs::remove_all(temporary_, ec);
  committed_ = true;
  lock_.reset();
}

void RunFolder::commit() {
  std::error_code ec;
  fs::path previous;
  if (fs::exists(destination_)) {
    previous = destination_.parent_path() /
               ("." + destination_.filename().string() + ".previous-" + std::to_string(::getpid()));
    fs::rename(destination_, previous, ec);
    if (ec) throw Error(destination_.string() + ": cannot replace: " + ec.message());
  }
  fs::rename(temporary_, destination_, ec);
  if (ec && !previous.empty()) {
    std::error_code restore;
    fs::rename(previous, destination_, restore);  // put the older run back
  }
  if (ec)
    throw Error(destination_.string() +
                ": cannot move the finished run into place: " + ec.message());
  committed_ = true;
  if (!previous.empty()) fs::remove_all(previous, ec);
}

}  // namespace spreadsim::io
