#pragma once
// A grey image as a detector delivers it: width x height intensities, row 0 at the top, as a TIFF
// stores it. Analysis maps (analysis::Map2D) have y upwards; xray/transmission.hpp turns one into
// the other.
#include <cstddef>
#include <optional>
#include <vector>

namespace spreadsim::xray {

struct Image {
  std::size_t width = 0, height = 0;
  std::vector<double> values;  // values[row * width + column]
  // The size of a (square) pixel on the object, where the file that held the image gives it.
  std::optional<double> pixel_m;

  Image() = default;
  Image(std::size_t width_, std::size_t height_, double fill = 0.0)
      : width(width_), height(height_), values(width_ * height_, fill) {}

  double& at(std::size_t column, std::size_t row) { return values[row * width + column]; }
  double at(std::size_t column, std::size_t row) const { return values[row * width + column]; }
  std::size_t size() const { return values.size(); }
};

}  // namespace spreadsim::xray
