#include "core/data_dir.hpp"

#include <system_error>

#include "spreadsim/build_info.hpp"

namespace spreadsim {
namespace {

// <prefix>/share/spreadsim when this process's binary is <prefix>/bin/spreadsim and that folder
// holds the scenarios; empty otherwise.
std::filesystem::path installed_data_dir() {
  std::error_code error;
  const std::filesystem::path binary = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return {};
  const std::filesystem::path share = binary.parent_path().parent_path() / "share" / "spreadsim";
  return std::filesystem::is_directory(share / "scenarios", error) ? share
                                                                   : std::filesystem::path{};
}

const std::filesystem::path& installed() {
  static const std::filesystem::path folder = installed_data_dir();
  return folder;
}

}  // namespace

std::filesystem::path data_dir() {
  return installed().empty() ? std::filesystem::path(build_info::source_dir) : installed();
}

std::filesystem::path reference_dir() {
  return installed().empty() ? std::filesystem::path(build_info::reference_dir)
                             : installed() / "data" / "reference";
}

}  // namespace spreadsim
