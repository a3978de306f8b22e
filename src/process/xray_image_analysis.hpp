#pragma once
// One measured layer from its exposures, as `spreadsim xray analyze` and the Python module analyse
// it: the settings from the options and the images, transmission, effective depth and statistics,
// the xray.json record, and the files of an xray folder.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/map_statistics.hpp"
#include "process/xray_conversion.hpp"
#include "xray/exposures.hpp"
#include "xray/layer_analysis.hpp"

namespace spreadsim::process {

// Everything but the images, the conversion and the layer's nominal thickness.
struct XrayImageOptions {
  double pixel_um = 0.0;         // 0: the powder image's own (its TIFF resolution tags)
  std::vector<std::size_t> roi;  // x0, y0, x1, y1 [image pixels, x1 and y1 excluded]; empty: all
  std::string spreading_axis = "x";  // image x (left to right) or y (top to bottom)
  std::string stack = "mean";        // how a stack's pages combine: mean or sum
  double transmission_floor = 1e-3;  // given to pixels at or below the dark level
  analysis::MapStatisticsSettings statistics;
};

// "mean" or "sum"; anything else throws.
xray::StackMode stack_mode(const std::string& stack);

struct AnalyzedImage {
  nlohmann::json metrics;  // xray.json
  xray::XrayLayer layer;
  xray::XraySettings settings;
};
// Throws for options out of range, a missing pixel size or a nominal thickness <= 0. A
// --pixel-um that differs from the powder image's own is said on stderr.
AnalyzedImage analyse_exposures(const xray::Exposures& exposures, double nominal_thickness_um,
                                const XrayImageOptions& options,
                                const ResolvedConversion& conversion);

// xray.json, the depth map (TIFF and PNG), the transmission PNG and the CDF and PSD tables, into
// `folder` (which must exist).
void write_image_analysis(const std::filesystem::path& folder, const AnalyzedImage& image);

// Clamped and extrapolated pixels on stderr, naming the powder image and `command_name`.
void warn_about_clamps(const AnalyzedImage& image, const std::string& powder,
                       const std::string& command_name);

}  // namespace spreadsim::process
