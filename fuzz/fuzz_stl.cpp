// The STL reader, ASCII and binary.
#include "fuzz_input.hpp"
#include "geometry/stl.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return spreadsim::fuzz::read_input(data, size, ".stl", [](const std::filesystem::path& file) {
    spreadsim::geometry::read_stl(file);
  });
}
