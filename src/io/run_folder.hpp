#pragma once
// An output folder that appears only when complete: everything is written into a temporary
// sibling folder, which `commit()` renames into place (replacing an older run of the same name).
#include <filesystem>
#include <optional>

#include "io/folder_lock.hpp"

namespace spreadsim::io {

class RunFolder {
 public:
  // Hidden temporary folders of this destination left by killed processes are removed.
  explicit RunFolder(std::filesystem::path destination);

  // A run that can be restarted works in the visible sibling `<destination>.partial`, which is
  // kept when the run fails so that its checkpoint can be continued. `continue_existing` opens
  // that folder as it is (a restart); otherwise an old one is cleared. Either way the folder is
  // locked while this object lives: a second process working in it is refused.
  static RunFolder resumable(std::filesystem::path destination, bool continue_existing);
  // The destination a `.partial` work folder belongs to.
  static std::filesystem::path destination_of_partial(const std::filesystem::path& partial);
  ~RunFolder();  // removes the temporary folder unless committed (or resumable)
  RunFolder(RunFolder&& other) noexcept;
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  const std::filesystem::path& path() const { return temporary_; }
  const std::filesystem::path& destination() const { return destination_; }
  std::filesystem::path file(const std::string& name) const { return temporary_ / name; }
  void commit();
  // Removes the folder now, for a run that failed before it had anything to keep.
  void discard();

 private:
  struct Resumable {};
  RunFolder(std::filesystem::path destination, Resumable, bool continue_existing);
  std::filesystem::path destination_, temporary_;
  bool committed_ = false;
  bool keep_on_failure_ = false;
  std::optional<FolderLock> lock_;
};

}  // namespace spreadsim::io
