// The TIFF reader (through libtiff): every page, every sample format it accepts.
#include "fuzz_input.hpp"
#include "xray/tiff_image.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return spreadsim::fuzz::read_input(data, size, ".tif", [](const std::filesystem::path& file) {
    spreadsim::xray::read_tiff(file);
  });
}
