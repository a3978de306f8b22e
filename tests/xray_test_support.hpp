#pragma once
// Builders shared by the X-ray tests: images of known effective depth, as a detector would record
// them through Beer-Lambert, written out independently of the code under test.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <tuple>

#include "analysis/map2d.hpp"
#include "xray/exposures.hpp"

namespace spreadsim::test {

// Pixel centres (x, y) in metres of an image with row 0 at the top, 10 um pixels, and y upwards
// as an analysis map has it.
struct PixelCentre {
  double x = 0.0, y = 0.0;
};
inline PixelCentre pixel_centre(const xray::Image& image, std::size_t column, std::size_t row,
                                double pixel_m = 10e-6) {
  return {(static_cast<double>(column) + 0.5) * pixel_m,
          (static_cast<double>(image.height - 1 - row) + 0.5) * pixel_m};
}

// powder = dark + (bare - dark) exp(-mu h(x, y)); bare and dark uniform; one page each.
inline xray::Exposures beer_lambert_exposures(std::size_t width, std::size_t height,
                                              const std::function<double(PixelCentre)>& depth_m,
                                              double mu_per_m, double bare = 10000.0,
                                              double dark = 100.0) {
  xray::Exposures e;
  e.powder = {"powder.tif", xray::Image(width, height), 1};
  e.bare = {"bare.tif", xray::Image(width, height, bare), 1};
  e.dark = xray::Frame{"dark.tif", xray::Image(width, height, dark), 1};
  for (std::size_t row = 0; row < height; ++row)
    for (std::size_t column = 0; column < width; ++column) {
      const double h = depth_m(pixel_centre(e.powder.image, column, row));
      e.powder.image.at(column, row) = dark + (bare - dark) * std::exp(-mu_per_m * h);
    }
  return e;
}

// An 8-bit TIFF whose directory precedes its pixels (libtiff writes it after them), cut after
// `kept_bytes` of the width x height pixel bytes: what an interrupted copy of a detector file
// looks like when the header survives.
inline void write_cut_tiff(const std::filesystem::path& file, std::uint16_t width,
                           std::uint16_t height, std::size_t kept_bytes) {
  std::string bytes = "II";
  const auto put = [&](std::uint32_t value, int size) {
    for (int k = 0; k < size; ++k) bytes += static_cast<char>((value >> (8 * k)) & 0xff);
  };
  const std::uint32_t data_offset = 8 + 2 + 8 * 12 + 4;
  put(42, 2);
  put(8, 4);  // the directory right after the header
  put(8, 2);  // entries: tag, type (3 short, 4 long), count, value
  for (const auto& [tag, type, value] : {std::tuple{256u, 3u, std::uint32_t{width}},
                                         {257u, 3u, std::uint32_t{height}},
                                         {258u, 3u, 8u},
                                         {259u, 3u, 1u},
                                         {262u, 3u, 1u},
                                         {273u, 4u, data_offset},
                                         {278u, 3u, std::uint32_t{height}},
                                         {279u, 4u, std::uint32_t{width} * height}}) {
    put(tag, 2);
    put(type, 2);
    put(1, 4);
    put(value, 4);
  }
  put(0, 4);  // no next directory
  bytes.append(kept_bytes, '\x40');
  std::ofstream(file, std::ios::binary) << bytes;
}

}  // namespace spreadsim::test
