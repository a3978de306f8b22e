// The particle table reader (CSV with id, x, y, z, diameter and optional velocities).
#include "fuzz_input.hpp"
#include "io/particle_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return spreadsim::fuzz::read_input(data, size, ".csv", [](const std::filesystem::path& file) {
    spreadsim::io::read_particle_table(file);
  });
}
