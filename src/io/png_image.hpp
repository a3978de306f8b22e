#pragma once
// 8-bit RGB raster images and their PNG files: the canvas the heatmap and the bitmap font draw on.
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace spreadsim::io {

using Rgb = std::array<std::uint8_t, 3>;

struct RgbImage {
  std::size_t width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // rows top to bottom, 3 bytes per pixel

  RgbImage() = default;
  RgbImage(std::size_t width_, std::size_t height_, Rgb fill = {255, 255, 255});

  Rgb pixel(std::size_t x, std::size_t y) const;
  // Signed coordinates so that drawing code can clip shapes that run off the canvas.
  void set_pixel(long x, long y, Rgb colour);
  void fill_rect(long x, long y, long w, long h, Rgb colour);
};

// Writes `file.tmp` and renames it, so a failed write never leaves a half-written `file`.
// Throws spreadsim::Error naming the file.
void write_png_rgb(const std::filesystem::path& file, std::size_t width, std::size_t height,
                   const std::vector<std::uint8_t>& rgb);
void write_png_rgb(const std::filesystem::path& file, const RgbImage& image);

// Any PNG, converted to 8-bit RGB (any alpha composited onto white).
RgbImage read_png_rgb(const std::filesystem::path& file);

}  // namespace spreadsim::io
