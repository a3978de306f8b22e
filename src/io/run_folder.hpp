#pragma once
// An output folder that appears only when complete: everything is written into a temporary
// sibling folder, which `commit()` renames into place (replacing an older run of the same name).
#include <filesystem>

namespace spreadsim::io {

class RunFolder {
 public:
  explicit RunFolder(std::filesystem::path destination);
  ~RunFolder();  // removes the temporary folder unless committed
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  const std::filesystem::path& path() const { return temporary_; }
  const std::filesystem::path& destination() const { return destination_; }
  std::filesystem::path file(const std::string& name) const { return temporary_ / name; }
  void commit();

 private:
  std::filesystem::path destination_, temporary_;
  bool committed_ = false;
};

}  // namespace spreadsim::io
