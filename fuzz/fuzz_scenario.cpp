// The scenario reader: TOML syntax, every section's keys and the resolution of a spreading
// scenario (sizes, time step, stages), which checks what the numbers imply.
#include "core/config.hpp"
#include "fuzz_input.hpp"
#include "process/explicit_scenario.hpp"
#include "process/spreading_setup.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return spreadsim::fuzz::read_input(data, size, ".toml", [](const std::filesystem::path& file) {
    spreadsim::ConfigDocument document = spreadsim::ConfigDocument::from_file(file);
    if (spreadsim::process::is_spreading_scenario(document))
      spreadsim::process::resolve_spreading_scenario(
          spreadsim::process::read_spreading_scenario(document));
    else
      spreadsim::process::read_explicit_scenario(document);
  });
}
