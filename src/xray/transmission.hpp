#pragma once
// Transmission T = (I_powder - I_dark) / (I_bare - I_dark) per pixel, and the step from image
// coordinates (row 0 at the top) to an analysis map (x along the spreading direction, y upwards).
#include <cstddef>
#include <optional>

#include "analysis/map2d.hpp"
#include "xray/exposures.hpp"

namespace spreadsim::xray {

// Pixels [x0, x1) x [y0, y1): columns and rows of the image.
struct PixelRegion {
  std::size_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// Pixels whose T falls outside (0, 1] are clamped so that -ln T stays finite and non-negative,
// and counted here so that a report can say how many (noise at the bare level gives T > 1;
// powder darker than the dark frame gives T <= 0).
struct TransmissionCounts {
  std::size_t pixels = 0;
  std::size_t not_positive = 0;  // T <= 0: set to the floor
  std::size_t above_one = 0;     // T > 1: set to 1
  std::size_t no_reference = 0;  // I_bare <= I_dark: no signal to divide by; set to 1
  double floor = 0.0;            // the clamp for T <= 0
  double mean_unclamped = 0.0;   // mean T of the pixels with a reference, before clamping
  std::size_t clamped() const { return not_positive + above_one + no_reference; }
};

struct Transmission {
  Image image;
  TransmissionCounts counts;
};

// Over `region` (the whole image without one); throws for a region outside the image or empty,
// or a floor outside (0, 1).
Transmission transmission(const Exposures& exposures, const std::optional<PixelRegion>& region,
                          double floor = 1e-3);

// Which image direction the tool spread along: x (left to right) or y (top to bottom).
enum class SpreadingAxis { image_x, image_y };

// The analysis map of an image with square pixels: x along the spreading direction, y upwards.
// For image_y the image is turned a quarter counter-clockwise, so top-to-bottom becomes x.
analysis::Map2D to_map(const Image& image, double pixel_m, SpreadingAxis axis);
// The image of an analysis map, spreading along image x: the inverse of to_map(image_x).
Image to_image(const analysis::Map2D& map);

}  // namespace spreadsim::xray
