#include "io/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <utility>

#include "core/error.hpp"

namespace spreadsim::io {
namespace {

int open_for_lock(const std::filesystem::path& path) {
  return ::open(path.c_str(), O_RDONLY | O_CLOEXEC);  // a folder opens read-only too
}

}  // namespace

std::optional<FolderLock> FolderLock::try_take(const std::filesystem::path& path) {
  const int fd = open_for_lock(path);
  if (fd < 0) throw Error(path.string() + ": cannot open to lock it");
  if (::flock(fd, LOCK_EX | LOCK_NB) == 0 || errno != EWOULDBLOCK) return FolderLock(fd);
  ::close(fd);
  return std::nullopt;
}

FolderLock FolderLock::take(const std::filesystem::path& path) {
  if (auto lock = try_take(path)) return std::move(*lock);
  throw Error(path.string() +
              ": in use by another spreadsim process; wait for it to end, or stop it (Ctrl-C or "
              "SIGTERM leave a checkpoint)");
}

FolderLock::FolderLock(FolderLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

FolderLock& FolderLock::operator=(FolderLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

bool lock_held(const std::filesystem::path& path) {
  const int fd = open_for_lock(path);
  if (fd < 0) return false;
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);
  return held;
}

}  // namespace spreadsim::io
