// The encoder trace reader of `spreadsim actuator fit` (CSV with time_s and position_um).
#include "actuator/trace.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return spreadsim::fuzz::read_input(data, size, ".csv", [](const std::filesystem::path& file) {
    spreadsim::actuator::read_trace(file);
  });
}
