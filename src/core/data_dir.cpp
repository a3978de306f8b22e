#include "core/data_dir.hpp"

#include <dlfcn.h>

#include <system_error>

#include "spreadsim/build_info.hpp"

namespace spreadsim {
namespace {

// The install prefix of the running code: <prefix>/bin/spreadsim, or the Python module as
// <prefix>/lib/python3.X/site-packages/spreadsim....so (where this function was loaded from).
std::filesystem::path install_prefix() {
  std::error_code error;
  const std::filesystem::path binary = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error && binary.filename().string().starts_with("spreadsim"))
    return binary.parent_path().parent_path();
  Dl_info module{};
  if (dladdr(reinterpret_cast<void*>(&install_prefix), &module) == 0 || !module.dli_fname)
    return {};
  return std::filesystem::weakly_canonical(module.dli_fname, error)
      .parent_path()
      .parent_path()
      .parent_path()
      .parent_path();
}

// <prefix>/share/spreadsim when it holds the scenarios; empty otherwise.
std::filesystem::path installed_data_dir() {
  std::error_code error;
  const std::filesystem::path share = install_prefix() / "share" / "spreadsim";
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
