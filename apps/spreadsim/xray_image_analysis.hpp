#pragma once
// One image pair analysed as `xray analyze` does it (transmission, effective depth, statistics,
// and the files of an xray folder), shared with `xray analyze-set`, which runs it per pair.
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "map_options.hpp"
#include "xray/layer_analysis.hpp"
#include "xray_options.hpp"

namespace spreadsim::cli {

// Everything but the images themselves and the layer's nominal thickness.
struct ImageAnalysisOptions {
  double pixel_um = 0.0;  // 0: the powder TIFF's own
  ConversionArguments conversion;
  std::vector<std::size_t> roi;
  std::string spreading_axis = "x";
  std::string stack = "mean";
  double transmission_floor = 1e-3;
  StatisticsArguments statistics;
  bool no_plots = false;
};
// --pixel-um, the conversion, --roi, --spreading-axis, --stack, --transmission-floor, the
// statistics and --no-plots.
void add_image_analysis_options(CLI::App* command, ImageAnalysisOptions& options);

struct ImagePair {
  std::string powder, bare, dark;  // dark empty: none
  double nominal_thickness_um = 0.0;
};

struct AnalyzedImage {
  nlohmann::json metrics;  // xray.json
  xray::XrayLayer layer;
  xray::XraySettings settings;
};
// Analyses the pair into `folder` (which must exist): xray.json, the depth and transmission maps,
// the CDF and PSD tables and, unless --no-plots, their plots. Says clamped and extrapolated
// pixels on stderr, naming the powder image.
AnalyzedImage analyze_image_into(const ImagePair& pair, const ImageAnalysisOptions& options,
                                 const ResolvedConversion& conversion,
                                 const std::filesystem::path& folder);

}  // namespace spreadsim::cli
