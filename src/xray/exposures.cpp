#include "xray/exposures.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/format.hpp"
#include "xray/tiff_image.hpp"

namespace spreadsim::xray {
namespace {

std::string size_text(const Image& image) {
  return std::to_string(image.width) + " x " + std::to_string(image.height);
}

void check_intensities(const Image& page, const std::filesystem::path& file, std::size_t index) {
  for (std::size_t row = 0; row < page.height; ++row)
    for (std::size_t column = 0; column < page.width; ++column) {
      const double v = page.at(column, row);
      if (std::isfinite(v) && v >= 0.0) continue;
      throw Error(file.string() + ": page " + std::to_string(index + 1) + ", pixel (" +
                  std::to_string(column) + ", " + std::to_string(row) + "): intensity " +
                  format_number(v) + " (intensities must be finite and not negative)");
    }
}

void check_same_size(const Frame& a, const Frame& b) {
  if (a.image.width != b.image.width || a.image.height != b.image.height)
    throw Error(b.file.string() + ": image is " + size_text(b.image) + " pixels, but " +
                a.file.string() + " is " + size_text(a.image));
}

}  // namespace

Frame frame_of(const std::filesystem::path& file, const std::vector<Image>& pages, StackMode mode) {
  if (pages.empty()) throw Error(file.string() + ": no image");
  Frame frame{file, Image(pages.front().width, pages.front().height), pages.size()};
  frame.image.pixel_m = pages.front().pixel_m;
  for (std::size_t k = 0; k < pages.size(); ++k) {
    if (pages[k].width != frame.image.width || pages[k].height != frame.image.height)
      throw Error(file.string() + ": page " + std::to_string(k + 1) + " is " + size_text(pages[k]) +
                  " pixels, page 1 " + size_text(pages.front()));
    check_intensities(pages[k], file, k);
    for (std::size_t i = 0; i < frame.image.size(); ++i)
      frame.image.values[i] += pages[k].values[i];
  }
  if (mode == StackMode::mean)
    for (double& v : frame.image.values) v /= static_cast<double>(pages.size());
  return frame;
}

Frame load_frame(const std::filesystem::path& file, StackMode mode) {
  return frame_of(file, read_tiff(file), mode);
}

double Exposures::dark_scale() const {
  return mode == StackMode::sum ? static_cast<double>(powder.pages) : 1.0;
}

Exposures exposures_of(Frame powder, Frame bare, std::optional<Frame> dark, StackMode mode) {
  Exposures e{std::move(powder), std::move(bare), std::move(dark), mode};
  check_same_size(e.powder, e.bare);
  if (e.dark) check_same_size(e.powder, *e.dark);
  if (mode == StackMode::sum && e.powder.pages != e.bare.pages)
    throw Error(e.bare.file.string() + ": " + std::to_string(e.bare.pages) + " pages, but " +
                e.powder.file.string() + " has " + std::to_string(e.powder.pages) +
                "; summed stacks must have as many frames (or average them)");
  return e;
}

Exposures load_exposures(const std::filesystem::path& powder, const std::filesystem::path& bare,
                         const std::optional<std::filesystem::path>& dark, StackMode mode) {
  return exposures_of(
      load_frame(powder, mode), load_frame(bare, mode),
      dark ? std::optional<Frame>(load_frame(*dark, StackMode::mean)) : std::nullopt, mode);
}

}  // namespace spreadsim::xray
