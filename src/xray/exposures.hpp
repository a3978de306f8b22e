#pragma once
// The images of one X-ray measurement: the layer (powder), the bare build plate and optionally
// the detector's dark current, each a TIFF stack whose pages are averaged or summed.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <vector>

#include "xray/image.hpp"

namespace spreadsim::xray {

enum class StackMode { mean, sum };

struct Frame {
  std::filesystem::path file;  // or, for pages held in memory, what errors call them
  Image image;
  std::size_t pages = 0;
  bool in_memory = false;
};

// Combines pages, which must share one size and hold finite, non-negative intensities. Errors
// name `file`, the page and the pixel.
Frame frame_of(const std::filesystem::path& file, const std::vector<Image>& pages, StackMode mode);
// Reads every page of a TIFF and combines them.
Frame load_frame(const std::filesystem::path& file, StackMode mode);

struct Exposures {
  Frame powder, bare;
  std::optional<Frame> dark;  // always the mean of its pages: the offset of one frame
  StackMode mode = StackMode::mean;

  // What to subtract from powder and bare: the dark frame times the frames summed in them.
  double dark_scale() const;
};

// Checks that the three sizes agree, and, for sums, that powder and bare sum the same number of
// frames (otherwise their ratio is not the transmission).
Exposures exposures_of(Frame powder, Frame bare, std::optional<Frame> dark, StackMode mode);
// Loads the three TIFFs (the dark frame averaged) and checks them as exposures_of does.
Exposures load_exposures(const std::filesystem::path& powder, const std::filesystem::path& bare,
                         const std::optional<std::filesystem::path>& dark, StackMode mode);

}  // namespace spreadsim::xray
