#pragma once
// Heatmap pictures of 2D maps (layer top surface, packing field, effective depth): the map in
// physical proportions with x (spreading) to the right and y upwards, physical axes, a title and
// a viridis colour bar, written as PNG.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "analysis/map2d.hpp"
#include "io/png_image.hpp"

namespace spreadsim::io {

struct HeatmapStyle {
  std::string title;
  std::string colour_label;  // beside the colour bar, e.g. "effective depth [um]"
  double value_scale = 1.0;  // displayed value = value * value_scale (1e6: metres as um)
  double axis_scale = 1e3;   // displayed coordinate = metres * axis_scale
  std::string axis_unit = "mm";
  std::optional<double> min{}, max{};  // colour range in displayed units; default the map's range
};

// Where the parts of the picture lie, in image pixels from the top-left corner.
struct PixelRect {
  long x = 0, y = 0, width = 0, height = 0;
};
struct HeatmapLayout {
  std::size_t width = 0, height = 0;  // the whole image
  PixelRect plot;                     // the map cells, inside a one-pixel frame
  PixelRect colour_bar;               // the colour bar, maximum at the top
};

// Tick values within [lo, hi] at a step of 1, 2, 2.5 or 5 x 10^k: the finest such step giving at
// most max_ticks, hence at least max_ticks / 2 (4 to 8 by default); one tick if the range is empty.
std::vector<double> nice_ticks(double lo, double hi, std::size_t max_ticks = 8);

HeatmapLayout heatmap_layout(const analysis::Map2D& map, const HeatmapStyle& style);
RgbImage render_heatmap(const analysis::Map2D& map, const HeatmapStyle& style);

// Throws spreadsim::Error naming the file for an invalid map or style or a failed write.
void write_heatmap_png(const std::filesystem::path& file, const analysis::Map2D& map,
                       const HeatmapStyle& style);

}  // namespace spreadsim::io
