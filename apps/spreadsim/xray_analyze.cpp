// spreadsim xray analyze: a measured layer from its TIFF images to xray.json, the effective-depth
// map (TIFF and PNG), the CDF and PSD tables and their plots.
#include <filesystem>
#include <iostream>
#include <optional>

#include "io/run_folder.hpp"
#include "map_options.hpp"
#include "xray/exposures.hpp"
#include "xray_image_analysis.hpp"
#include "xray_options.hpp"

namespace spreadsim::cli {
namespace {

namespace fs = std::filesystem;

struct XrayAnalyzeArguments {
  ImagePair pair;
  ImageAnalysisOptions options;
  std::string out;
};

void analyze(const XrayAnalyzeArguments& a) {
  const auto conversion = process::resolve_conversion(a.options.conversion, "analyze");
  const fs::path out =
      a.out.empty() ? fs::path(a.pair.powder).parent_path() / "xray" : fs::path(a.out);
  io::RunFolder folder(out);
  const process::AnalyzedImage image =
      analyze_image_into(a.pair, a.options, conversion, folder.path(), "analyze");
  folder.commit();
  std::cout << "xray folder: " << out.string() << "\n";
  for (const char* key :
       {"coverage", "effective_depth_mean_um", "effective_depth_mean_covered_um",
        "packing_fraction_mean", "variance_um2", "psd_peak_wavelength_mm_spreading",
        "psd_peak_wavelength_mm_transverse", "transmission_clamped_pixels"})
    std::cout << key << ": " << image.metrics[key] << "\n";
}

}  // namespace

process::AnalyzedImage analyze_image_into(const ImagePair& pair,
                                          const ImageAnalysisOptions& options,
                                          const process::ResolvedConversion& conversion,
                                          const fs::path& folder, const std::string& command_name) {
  process::XrayImageOptions image_options = options.image;
  image_options.statistics = statistics_settings(options.statistics);
  const auto exposures = xray::load_exposures(
      pair.powder, pair.bare, pair.dark.empty() ? std::nullopt : std::optional<fs::path>(pair.dark),
      process::stack_mode(image_options.stack));
  const process::AnalyzedImage image =
      process::analyse_exposures(exposures, pair.nominal_thickness_um, image_options, conversion);
  process::write_image_analysis(folder, image);
  if (!options.no_plots) plot_depth_statistics(folder, "xray " + command_name);
  process::warn_about_clamps(image, pair.powder, command_name);
  return image;
}

void add_image_analysis_options(CLI::App* cmd, ImageAnalysisOptions& o) {
  cmd->add_option("--pixel-um", o.image.pixel_um,
                  "Pixel size on the layer [um] (default: from the powder TIFF's resolution tags; "
                  "without them, required)")
      ->check(CLI::PositiveNumber);
  add_conversion_options(cmd, o.conversion);
  cmd->add_option("--roi", o.image.roi,
                  "Region of interest x0,y0,x1,y1 [image pixels, x1 and y1 excluded]")
      ->delimiter(',')
      ->expected(4)
      ->check(CLI::NonNegativeNumber);
  cmd->add_option(
         "--spreading-axis", o.image.spreading_axis,
         "Image direction of spreading: x (left to right) or y (top to bottom) (default x)")
      ->check(CLI::IsMember({"x", "y"}));
  cmd->add_option("--stack", o.image.stack,
                  "Combine the pages of a stack: mean or sum (default mean)")
      ->check(CLI::IsMember({"mean", "sum"}));
  cmd->add_option("--transmission-floor", o.image.transmission_floor,
                  "Transmission given to pixels at or below the dark level (default 1e-3)")
      ->check(CLI::Range(1e-12, 0.5));
  add_statistics_options(cmd, o.statistics);
  cmd->add_flag("--no-plots", o.no_plots,
                "Do not run tools/plot_layer.py for the CDF and PSD plots");
}

void add_xray_analyze_command(CLI::App& xray) {
  auto a = std::make_shared<XrayAnalyzeArguments>();
  CLI::App* cmd = xray.add_subcommand(
      "analyze",
      "Measured layer: transmission, effective depth, coverage, CDF and directional PSD");
  cmd->add_option("--powder", a->pair.powder, "TIFF of the layer (a multi-page stack is combined)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--bare", a->pair.bare, "TIFF of the bare build plate, same size")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--dark", a->pair.dark,
                  "TIFF of the dark current, subtracted from both (default: none)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--nominal-thickness-um", a->pair.nominal_thickness_um,
                  "Nominal layer thickness: packing fraction = mean depth / thickness [um]")
      ->required()
      ->check(CLI::PositiveNumber);
  add_image_analysis_options(cmd, a->options);
  cmd->add_option("--out", a->out, "Folder to write (default: xray/ beside the powder image)");
  cmd->callback([a] { analyze(*a); });
}

}  // namespace spreadsim::cli
