#include "io/run_folder.hpp"

#include <unistd.h>

#include <string>

#include "core/error.hpp"

namespace spreadsim::io {

namespace fs = std::filesystem;

RunFolder::RunFolder(fs::path destination) : destination_(fs::absolute(std::move(destination))) {
  if (destination_.filename().empty()) destination_ = destination_.parent_path();
  const fs::path parent = destination_.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw Error(parent.string() + ": cannot create folder: " + ec.message());
  temporary_ = parent / ("." + destination_.filename().string() + ".incomplete-" +
                         std::to_string(::getpid()));
  fs::remove_all(temporary_, ec);
  fs::create_directory(temporary_, ec);
  if (ec) throw Error(temporary_.string() + ": cannot create folder: " + ec.message());
}

RunFolder::~RunFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(temporary_, ec);
}

void RunFolder::commit() {
  std::error_code ec;
  fs::path previous;
  if (fs::exists(destination_)) {
    previous = destination_.parent_path() / ("." + destination_.filename().string() + ".previous-" +
                                             std::to_string(::getpid()));
    fs::rename(destination_, previous, ec);
    if (ec) throw Error(destination_.string() + ": cannot replace: " + ec.message());
  }
  fs::rename(temporary_, destination_, ec);
  if (ec && !previous.empty()) {
    std::error_code restore;
    fs::rename(previous, destination_, restore);  // put the older run back
  }
  if (ec) throw Error(destination_.string() + ": cannot move the finished run into place: " + ec.message());
  committed_ = true;
  if (!previous.empty()) fs::remove_all(previous, ec);
}

}  // namespace spreadsim::io
