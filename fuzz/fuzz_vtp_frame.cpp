// The frame reader of `spreadsim analyze`: a VTK PolyData file (.vtp) with points and a
// "diameter" point array.
#include "fuzz_input.hpp"
#include "io/particle_state.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return spreadsim::fuzz::read_input(data, size, ".vtp", [](const std::filesystem::path& file) {
    spreadsim::io::read_spheres(file);
  });
}
