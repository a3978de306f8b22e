#pragma once
// Advisory locks (flock(2)) that say a process is working in a folder or on a study's case. The
// kernel drops a lock when its holder exits, however it ends (kill -9 included), so a lock never
// goes stale on its own host. A lock on a directory stays with it when it is renamed.
#include <filesystem>
#include <optional>

namespace spreadsim::io {

class FolderLock {
 public:
  // The lock of `path` (a folder or a file, which must exist), or nothing when another process
  // holds it. A file system without flock support (some network mounts) gives a lock that does
  // not exclude.
  static std::optional<FolderLock> try_take(const std::filesystem::path& path);
  // As try_take, but throws spreadsim::Error saying that `path` is in use.
  static FolderLock take(const std::filesystem::path& path);

  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

  // The descriptor the lock is held through (a lock file's, to write its holder into).
  int descriptor() const { return fd_; }

 private:
  explicit FolderLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

// Whether some open file (of this process or another) holds the lock of `path`.
bool lock_held(const std::filesystem::path& path);

}  // namespace spreadsim::io
