#include "xray/transmission.hpp"

#include "core/error.hpp"
#include "core/format.hpp"

namespace spreadsim::xray {
namespace {

PixelRegion checked_region(const std::optional<PixelRegion>& region, const Image& image) {
  if (!region) return {0, 0, image.width, image.height};
  const PixelRegion r = *region;
  if (!(r.x1 > r.x0 && r.y1 > r.y0 && r.x1 <= image.width && r.y1 <= image.height))
    throw Error("region of interest " + std::to_string(r.x0) + "," + std::to_string(r.y0) + "," +
                std::to_string(r.x1) + "," + std::to_string(r.y1) + " is empty or outside the " +
                std::to_string(image.width) + " x " + std::to_string(image.height) + " image");
  return r;
}

// Applies the clamps of TransmissionCounts to one pixel's signal and reference.
double clamped_transmission(double signal, double reference, TransmissionCounts& counts,
                            double& unclamped_sum) {
  if (!(reference > 0.0)) {
    ++counts.no_reference;
    return 1.0;
  }
  const double t = signal / reference;
  unclamped_sum += t;
  if (t <= 0.0) {
    ++counts.not_positive;
    return counts.floor;
  }
  if (t > 1.0) {
    ++counts.above_one;
    return 1.0;
  }
  return t;
}

}  // namespace

Transmission transmission(const Exposures& e, const std::optional<PixelRegion>& region,
                          double floor) {
  if (!(floor > 0.0 && floor < 1.0))
    throw Error("transmission floor must lie in (0, 1), not " + format_number(floor));
  const PixelRegion r = checked_region(region, e.powder.image);
  Transmission out{Image(r.x1 - r.x0, r.y1 - r.y0), {}};
  out.counts.pixels = out.image.size();
  out.counts.floor = floor;
  const double dark_scale = e.dark_scale();
  double unclamped_sum = 0.0;
  for (std::size_t row = r.y0; row < r.y1; ++row)
    for (std::size_t column = r.x0; column < r.x1; ++column) {
      const double dark = e.dark ? dark_scale * e.dark->image.at(column, row) : 0.0;
      out.image.at(column - r.x0, row - r.y0) =
          clamped_transmission(e.powder.image.at(column, row) - dark,
                               e.bare.image.at(column, row) - dark, out.counts, unclamped_sum);
    }
  const std::size_t referenced = out.counts.pixels - out.counts.no_reference;
  out.counts.mean_unclamped =
      referenced > 0 ? unclamped_sum / static_cast<double>(referenced) : 0.0;
  return out;
}

analysis::Map2D to_map(const Image& image, double pixel_m, SpreadingAxis axis) {
  if (!(pixel_m > 0.0)) throw Error("pixel size must be positive");
  const bool rows = axis == SpreadingAxis::image_y;
  analysis::Map2D map(rows ? image.height : image.width, rows ? image.width : image.height, pixel_m,
                      pixel_m);
  for (std::size_t iy = 0; iy < map.ny; ++iy)
    for (std::size_t ix = 0; ix < map.nx; ++ix)
      map.at(ix, iy) = rows ? image.at(iy, ix) : image.at(ix, image.height - 1 - iy);
  return map;
}

Image to_image(const analysis::Map2D& map) {
  Image image(map.nx, map.ny);
  for (std::size_t iy = 0; iy < map.ny; ++iy)
    for (std::size_t ix = 0; ix < map.nx; ++ix) image.at(ix, map.ny - 1 - iy) = map.at(ix, iy);
  return image;
}

}  // namespace spreadsim::xray
