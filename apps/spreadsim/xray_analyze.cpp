// spreadsim xray analyze: a measured layer from its TIFF images to xray.json, the effective-depth
// map (TIFF and PNG), the CDF and PSD tables and their plots.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>

#include "core/error.hpp"
#include "io/heatmap_png.hpp"
#include "io/map_report.hpp"
#include "io/report_files.hpp"
#include "io/run_folder.hpp"
#include "map_options.hpp"
#include "xray/layer_analysis.hpp"
#include "xray/tiff_image.hpp"
#include "xray_image_analysis.hpp"
#include "xray_options.hpp"

namespace spreadsim::cli {
namespace {

namespace fs = std::filesystem;
constexpr double um = 1e6;

// --pixel-um where given (a TIFF's own size that differs is named on stderr), else the powder
// TIFF's resolution; neither is an error: a guessed size would scale every wavelength.
double pixel_m_of(const ImagePair& pair, const ImageAnalysisOptions& o, const xray::Exposures& e) {
  const std::optional<double> stored = e.powder.image.pixel_m;
  if (o.pixel_um > 0.0) {
    if (stored && std::abs(*stored * um - o.pixel_um) > 1e-6 * o.pixel_um)
      std::cerr << "spreadsim xray analyze: --pixel-um " << o.pixel_um << " replaces the "
                << *stored * um << " um of " << pair.powder << "'s resolution tags\n";
    return o.pixel_um * 1e-6;
  }
  if (!stored)
    throw Error(pair.powder +
                " gives no pixel size (no resolution tags with a unit): give --pixel-um");
  return *stored;
}

xray::XraySettings settings_from(const ImagePair& pair, const ImageAnalysisOptions& o,
                                 const xray::Exposures& e) {
  xray::XraySettings s;
  static_cast<analysis::MapStatisticsSettings&>(s) = statistics_settings(o.statistics);
  s.pixel_m = pixel_m_of(pair, o, e);
  s.nominal_thickness_m = pair.nominal_thickness_um * 1e-6;
  if (!o.roi.empty()) s.region = xray::PixelRegion{o.roi[0], o.roi[1], o.roi[2], o.roi[3]};
  s.spreading_axis =
      o.spreading_axis == "y" ? xray::SpreadingAxis::image_y : xray::SpreadingAxis::image_x;
  s.transmission_floor = o.transmission_floor;
  return s;
}

nlohmann::json frame_record(const xray::Frame& frame) {
  return {{"file", absolute_path(frame.file)}, {"pages", frame.pages}};
}

nlohmann::json xray_metrics(const ImagePair& pair, const ImageAnalysisOptions& o,
                            const xray::Exposures& e, const xray::XrayLayer& layer,
                            const xray::XraySettings& s, const nlohmann::json& conversion) {
  const auto& c = layer.counts;
  nlohmann::json m = io::depth_statistics_metrics(layer.depth, s);
  m.update(conversion);
  m.update({{"variance_um2", layer.depth.statistics.variance * um * um},
            {"packing_fraction_mean", layer.packing_fraction_mean},
            {"nominal_thickness_um", pair.nominal_thickness_um},
            {"pixel_um", s.pixel_m * um},
            {"pixel_from", o.pixel_um > 0.0 ? "--pixel-um" : "the powder TIFF's resolution tags"},
            {"pixels", {layer.effective_depth.nx, layer.effective_depth.ny}},
            {"roi_px", o.roi.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.roi)},
            {"spreading_axis", o.spreading_axis},
            {"stack", o.stack},
            {"powder", frame_record(e.powder)},
            {"bare", frame_record(e.bare)},
            {"dark", e.dark ? frame_record(*e.dark) : nlohmann::json(nullptr)},
            {"transmission_pixels", c.pixels},
            {"transmission_clamped_pixels", c.clamped()},
            {"transmission_not_positive_pixels", c.not_positive},
            {"transmission_above_one_pixels", c.above_one},
            {"transmission_no_reference_pixels", c.no_reference},
            {"transmission_floor", c.floor},
            {"transmission_mean_unclamped", c.mean_unclamped},
            {"calibration_extrapolated_pixels", layer.extrapolated_pixels}});
  return m;
}

void write_maps(const fs::path& folder, const xray::XrayLayer& layer, double pixel_m) {
  analysis::Map2D depth_um = layer.effective_depth;
  for (double& v : depth_um.values) v *= um;
  xray::write_tiff(folder / "effective_depth.tif", {xray::to_image(depth_um)},
                   {xray::TiffSampleFormat::float32, pixel_m, "effective depth [um]"});
  io::write_heatmap_png(folder / "effective_depth.png", layer.effective_depth,
                        {"Effective depth (X-ray)", "effective depth [um]", um});
  io::HeatmapStyle transmission{"Transmission", "transmission [-]", 1.0};
  transmission.max = 1.0;
  io::write_heatmap_png(folder / "transmission.png", layer.transmission, transmission);
}

void warn_about_clamps(const std::string& powder, const xray::XrayLayer& layer) {
  const auto& c = layer.counts;
  if (c.clamped() > 0)
    std::cerr << "spreadsim xray analyze: " << powder << ": " << c.clamped() << " of " << c.pixels
              << " pixels had a transmission outside (0, 1] and were clamped (" << c.not_positive
              << " at or below 0, " << c.above_one << " above 1, " << c.no_reference
              << " with bare <= dark); see xray.json\n";
  if (layer.extrapolated_pixels > 0)
    std::cerr << "spreadsim xray analyze: " << powder << ": " << layer.extrapolated_pixels
              << " pixels lie deeper than the calibration curve reaches (extrapolated)\n";
}

struct XrayAnalyzeArguments {
  ImagePair pair;
  ImageAnalysisOptions options;
  std::string out;
};

void analyze(const XrayAnalyzeArguments& a) {
  const auto conversion = resolve_conversion(a.options.conversion, "analyze");
  const fs::path out =
      a.out.empty() ? fs::path(a.pair.powder).parent_path() / "xray" : fs::path(a.out);
  io::RunFolder folder(out);
  const AnalyzedImage image = analyze_image_into(a.pair, a.options, conversion, folder.path());
  folder.commit();
  std::cout << "xray folder: " << out.string() << "\n";
  for (const char* key :
       {"coverage", "effective_depth_mean_um", "effective_depth_mean_covered_um",
        "packing_fraction_mean", "variance_um2", "psd_peak_wavelength_mm_spreading",
        "psd_peak_wavelength_mm_transverse", "transmission_clamped_pixels"})
    std::cout << key << ": " << image.metrics[key] << "\n";
}

}  // namespace

AnalyzedImage analyze_image_into(const ImagePair& pair, const ImageAnalysisOptions& options,
                                 const ResolvedConversion& conversion, const fs::path& folder) {
  const auto exposures = xray::load_exposures(
      pair.powder, pair.bare, pair.dark.empty() ? std::nullopt : std::optional<fs::path>(pair.dark),
      options.stack == "sum" ? xray::StackMode::sum : xray::StackMode::mean);
  AnalyzedImage image;
  image.settings = settings_from(pair, options, exposures);
  image.layer = xray::analyse_xray_layer(exposures, conversion.conversion, image.settings);
  image.metrics =
      xray_metrics(pair, options, exposures, image.layer, image.settings, conversion.record);
  io::write_json_file(folder / "xray.json", image.metrics);
  write_maps(folder, image.layer, image.settings.pixel_m);
  io::write_depth_tables(folder, image.layer.depth);
  if (!options.no_plots) plot_depth_statistics(folder, "xray analyze");
  warn_about_clamps(pair.powder, image.layer);
  return image;
}

void add_image_analysis_options(CLI::App* cmd, ImageAnalysisOptions& o) {
  cmd->add_option("--pixel-um", o.pixel_um,
                  "Pixel size on the layer [um] (default: from the powder TIFF's resolution tags; "
                  "without them, required)")
      ->check(CLI::PositiveNumber);
  add_conversion_options(cmd, o.conversion);
  cmd->add_option("--roi", o.roi,
                  "Region of interest x0,y0,x1,y1 [image pixels, x1 and y1 excluded]")
      ->delimiter(',')
      ->expected(4)
      ->check(CLI::NonNegativeNumber);
  cmd->add_option(
         "--spreading-axis", o.spreading_axis,
         "Image direction of spreading: x (left to right) or y (top to bottom) (default x)")
      ->check(CLI::IsMember({"x", "y"}));
  cmd->add_option("--stack", o.stack, "Combine the pages of a stack: mean or sum (default mean)")
      ->check(CLI::IsMember({"mean", "sum"}));
  cmd->add_option("--transmission-floor", o.transmission_floor,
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
