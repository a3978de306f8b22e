// The checkpoint reader: the header and CRC of the current format, and the unchecked state of
// the first format, restored into a small simulation (a fresh one for each input, since a
// refused restore may leave the one it was reading into half-restored, as a run discards it).
#include "checkpoint_fixture.hpp"
#include "fuzz_input.hpp"
#include "io/checkpoint.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return spreadsim::fuzz::read_input(data, size, ".bin", [](const std::filesystem::path& file) {
    const auto simulation = spreadsim::fuzz::checkpoint_simulation();
    spreadsim::io::read_checkpoint(file, *simulation, {0, "the fuzz target"});
  });
}
