#pragma once
// One image pair analysed as `xray analyze` does it (process::analyse_exposures, and the files of
// an xray folder), shared with `xray analyze-set`, which runs it per pair.
#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include "map_options.hpp"
#include "process/xray_image_analysis.hpp"
#include "xray_options.hpp"

namespace spreadsim::cli {

// Everything but the images themselves and the layer's nominal thickness.
struct ImageAnalysisOptions {
  process::XrayImageOptions image;  // its statistics come from `statistics`
  process::XrayConversionRequest conversion;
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

// Analyses the pair into `folder` (which must exist): the files of
// process::write_image_analysis and, unless --no-plots, the CDF and PSD plots. Says clamped and
// extrapolated pixels on stderr, naming the powder image.
process::AnalyzedImage analyze_image_into(const ImagePair& pair,
                                          const ImageAnalysisOptions& options,
                                          const process::ResolvedConversion& conversion,
                                          const std::filesystem::path& folder,
                                          const std::string& command_name);

}  // namespace spreadsim::cli
