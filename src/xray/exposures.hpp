#pragma once
// The images of one X-ray measurement: the layer (powder), the bare build plate and optionally
// the detector's dark current, each a TIFF stack whose pages are averaged or summed.
#include <cstddef>
#include <filesystem>
#include <optional>

#include "xray/image.hpp"

namespace spreadsim::xray {

enum class StackMode { mean, sum };

struct Frame {
  std::filesystem::path file;
  Image image;
  std::size_t pages = 0;
};

// Reads every page, which must share one size and hold finite, non-negative intensities, and
// combines them. Errors name the file, the page and the pixel.
Frame load_frame(const std::filesystem::path& file, StackMode mode);

struct Exposures {
  Frame powder, bare;
  std::optional<Frame> dark;  // always the mean of its pages: the offset of one frame
  StackMode mode = StackMode::mean;

  // What to subtract from powder and bare: the dark frame times the frames summed in them.
  double dark_scale() const;
};

// Loads the three and checks that their sizes agree, and, for sums, that powder and bare sum the
// same number of frames (otherwise their ratio is not the transmission).
Exposures load_exposures(const std::filesystem::path& powder, const std::filesystem::path& bare,
                         const std::optional<std::filesystem::path>& dark, StackMode mode);

}  // namespace spreadsim::xray
