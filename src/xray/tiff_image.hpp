#pragma once
// TIFF images through libtiff: every page of a file (multi-page stacks as detectors write them),
// and grey images written in 8 or 16-bit integers or 32-bit floats. Errors name the file, the page
// and what libtiff said.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "xray/image.hpp"

namespace spreadsim::xray {

// One sample per pixel (grey, min-is-black), 8/16/32-bit unsigned or signed integers or 32/64-bit
// floats, in strips or tiles, with any compression libtiff decodes. Each page's pixel size comes
// from its resolution tags when they give a unit (inch or centimetre, or ImageJ's "unit=" in the
// description with no TIFF unit) and equal x and y resolutions.
std::vector<Image> read_tiff(const std::filesystem::path& file);

enum class TiffSampleFormat { uint8, uint16, float32 };

struct TiffWriteOptions {
  TiffSampleFormat format;
  double pixel_m;           // > 0: stored as the resolution (pixels per cm), as ImageJ reads it
  std::string description;  // ImageDescription tag, e.g. the unit of the values

  TiffWriteOptions(TiffSampleFormat format_ = TiffSampleFormat::float32, double pixel_m_ = 0.0,
                   std::string description_ = {})
      : format(format_), pixel_m(pixel_m_), description(std::move(description_)) {}
};

// One page per image. Integer formats take the values rounded to the nearest integer; a value
// outside the format's range is an error, never clipped.
void write_tiff(const std::filesystem::path& file, const std::vector<Image>& pages,
                const TiffWriteOptions& options = {});

}  // namespace spreadsim::xray
