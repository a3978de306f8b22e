#include "io/png_image.hpp"

#include <png.h>

#include <algorithm>
#include <climits>
#include <cstring>
#include <string>
#include <system_error>

#include "core/error.hpp"

namespace spreadsim::io {
namespace {

// libpng's simplified API reports errors through png_image::message instead of longjmp, so no
// setjmp is needed and C++ objects on the stack are unwound normally.
png_image blank_png_image() {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  return image;
}

std::string png_message(const png_image& image) {
  return image.message[0] != '\0' ? std::string(image.message) : std::string("libpng error");
}

void check_dimensions(const std::filesystem::path& file, std::size_t width, std::size_t height,
                      std::size_t bytes) {
  if (width == 0 || height == 0)
    throw Error(file.string() + ": cannot write an empty image (" + std::to_string(width) + " x " +
                std::to_string(height) + ")");
  // The stride is a png_int_32 count of bytes per row.
  if (width > static_cast<std::size_t>(INT_MAX) / 3 || height > PNG_UINT_31_MAX)
    throw Error(file.string() + ": image too large for PNG");
  if (bytes != width * height * 3)
    throw Error(file.string() + ": RGB buffer has " + std::to_string(bytes) + " bytes, expected " +
                std::to_string(width * height * 3));
}

}  // namespace

RgbImage::RgbImage(std::size_t width_, std::size_t height_, Rgb fill)
    : width(width_), height(height_), rgb(width_ * height_ * 3) {
  for (std::size_t i = 0; i < rgb.size(); i += 3) std::copy(fill.begin(), fill.end(), &rgb[i]);
}

Rgb RgbImage::pixel(std::size_t x, std::size_t y) const {
  const std::size_t i = (y * width + x) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

void RgbImage::set_pixel(long x, long y, Rgb colour) {
  if (x < 0 || y < 0 || x >= static_cast<long>(width) || y >= static_cast<long>(height)) return;
  const std::size_t i = (static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x)) * 3;
  std::copy(colour.begin(), colour.end(), &rgb[i]);
}

void RgbImage::fill_rect(long x, long y, long w, long h, Rgb colour) {
  for (long row = y; row < y + h; ++row)
    for (long column = x; column < x + w; ++column) set_pixel(column, row, colour);
}

void write_png_rgb(const std::filesystem::path& file, std::size_t width, std::size_t height,
                   const std::vector<std::uint8_t>& rgb) {
  check_dimensions(file, width, height, rgb.size());
  std::filesystem::path temporary = file;
  temporary += ".tmp";
  png_image image = blank_png_image();
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_RGB;
  const auto stride = static_cast<png_int_32>(width * 3);
  if (!png_image_write_to_file(&image, temporary.c_str(), 0, rgb.data(), stride, nullptr)) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw Error(file.string() + ": cannot write PNG: " + png_message(image));
  }
  std::error_code ec;
  std::filesystem::rename(temporary, file, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw Error(file.string() + ": cannot rename " + temporary.string() + ": " + ec.message());
  }
}

void write_png_rgb(const std::filesystem::path& file, const RgbImage& image) {
  write_png_rgb(file, image.width, image.height, image.rgb);
}

RgbImage read_png_rgb(const std::filesystem::path& file) {
  png_image image = blank_png_image();
  if (!png_image_begin_read_from_file(&image, file.c_str()))
    throw Error(file.string() + ": cannot read PNG: " + png_message(image));
  image.format = PNG_FORMAT_RGB;
  RgbImage result;
  result.width = image.width;
  result.height = image.height;
  result.rgb.resize(PNG_IMAGE_SIZE(image));
  const png_color white{255, 255, 255};
  // On failure libpng has already freed its state; only the message remains.
  if (!png_image_finish_read(&image, &white, result.rgb.data(), 0, nullptr))
    throw Error(file.string() + ": cannot read PNG: " + png_message(image));
  return result;
}

}  // namespace spreadsim::io
