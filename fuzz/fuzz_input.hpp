#pragma once
// What the fuzz targets share: every reader takes a path, so each input is written to a file of
// this process (in /dev/shm when it exists) and read back; a spreadsim::Error is the reader
// refusing the input, as it should, and anything else (a crash, a sanitizer report, another
// exception) is a defect the fuzzer reports.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"

namespace spreadsim::fuzz {

inline std::filesystem::path input_file(const std::uint8_t* data, std::size_t size,
                                        const std::string& extension) {
  const std::filesystem::path folder = std::filesystem::is_directory("/dev/shm")
                                           ? "/dev/shm"
                                           : std::filesystem::temp_directory_path();
  const std::filesystem::path file =
      folder / ("spreadsim-fuzz-" + std::to_string(::getpid()) + extension);
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return file;
}

// Runs `read` on the input's file; a spreadsim::Error is an accepted refusal.
template <typename Read>
int read_input(const std::uint8_t* data, std::size_t size, const std::string& extension,
               Read read) {
  try {
    read(input_file(data, size, extension));
  } catch (const Error&) {
  }
  return 0;
}

}  // namespace spreadsim::fuzz
