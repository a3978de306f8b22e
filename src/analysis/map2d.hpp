#pragma once
// A scalar field on a regular 2D grid with physical pixel sizes: the common currency of the
// layer analysis (packing-fraction field, effective-depth maps, measured X-ray maps).
#include <cstddef>
#include <vector>

namespace spreadsim::analysis {

struct Map2D {
  std::size_t nx = 0, ny = 0;  // pixels along x (spreading) and y (transverse)
  double pixel_x_m = 0.0, pixel_y_m = 0.0;
  double origin_x_m = 0.0, origin_y_m = 0.0;  // lower-left corner of pixel (0, 0)
  std::vector<double> values;                 // values[iy * nx + ix]

  Map2D() = default;
  Map2D(std::size_t nx_, std::size_t ny_, double px, double py, double x0 = 0.0, double y0 = 0.0)
      : nx(nx_),
        ny(ny_),
        pixel_x_m(px),
        pixel_y_m(py),
        origin_x_m(x0),
        origin_y_m(y0),
        values(nx_ * ny_, 0.0) {}

  double& at(std::size_t ix, std::size_t iy) { return values[iy * nx + ix]; }
  double at(std::size_t ix, std::size_t iy) const { return values[iy * nx + ix]; }
  double centre_x(std::size_t ix) const {
    return origin_x_m + (static_cast<double>(ix) + 0.5) * pixel_x_m;
  }
  double centre_y(std::size_t iy) const {
    return origin_y_m + (static_cast<double>(iy) + 0.5) * pixel_y_m;
  }
  double width_m() const { return static_cast<double>(nx) * pixel_x_m; }
  double height_m() const { return static_cast<double>(ny) * pixel_y_m; }
  std::size_t size() const { return values.size(); }
};

}  // namespace spreadsim::analysis
