#include "process/xray_image_analysis.hpp"

#include <cmath>
#include <iostream>
#include <optional>

#include "core/error.hpp"
#include "core/format.hpp"
#include "io/heatmap_png.hpp"
#include "io/map_report.hpp"
#include "io/report_files.hpp"
#include "xray/tiff_image.hpp"

namespace spreadsim::process {
namespace {

constexpr double um = 1e6;

void check_options(const XrayImageOptions& o, double nominal_thickness_um) {
  if (!(nominal_thickness_um > 0.0))
    throw Error("nominal thickness " + format_number(nominal_thickness_um) +
                " um: must be positive");
  if (!(o.pixel_um >= 0.0))
    throw Error("pixel size " + format_number(o.pixel_um) + " um: not >= 0");
  if (!o.roi.empty() && o.roi.size() != 4)
    throw Error("roi: give four pixel indices x0, y0, x1, y1, got " + std::to_string(o.roi.size()));
  if (o.spreading_axis != "x" && o.spreading_axis != "y")
    throw Error("spreading axis '" + o.spreading_axis + "': x or y");
  if (!(o.transmission_floor >= 1e-12 && o.transmission_floor <= 0.5))
    throw Error("transmission floor " + format_number(o.transmission_floor) +
                ": must lie in [1e-12, 0.5]");
}

// The given pixel size where there is one (a TIFF's own size that differs is named on stderr),
// else the powder image's resolution; neither is an error: a guessed size would scale every
// wavelength.
double pixel_m_of(const XrayImageOptions& o, const xray::Exposures& e) {
  const std::optional<double> stored = e.powder.image.pixel_m;
  if (o.pixel_um > 0.0) {
    if (stored && std::abs(*stored * um - o.pixel_um) > 1e-6 * o.pixel_um)
      std::cerr << "spreadsim xray analyze: --pixel-um " << o.pixel_um << " replaces the "
                << *stored * um << " um of " << e.powder.file.string() << "'s resolution tags\n";
    return o.pixel_um * 1e-6;
  }
  if (!stored)
    throw Error(e.powder.file.string() +
                " gives no pixel size (no resolution tags with a unit): give --pixel-um");
  return *stored;
}

xray::XraySettings settings_from(const XrayImageOptions& o, double nominal_thickness_um,
                                 const xray::Exposures& e) {
  xray::XraySettings s;
  static_cast<analysis::MapStatisticsSettings&>(s) = o.statistics;
  s.pixel_m = pixel_m_of(o, e);
  s.nominal_thickness_m = nominal_thickness_um * 1e-6;
  if (!o.roi.empty()) s.region = xray::PixelRegion{o.roi[0], o.roi[1], o.roi[2], o.roi[3]};
  s.spreading_axis =
      o.spreading_axis == "y" ? xray::SpreadingAxis::image_y : xray::SpreadingAxis::image_x;
  s.transmission_floor = o.transmission_floor;
  return s;
}

nlohmann::json frame_record(const xray::Frame& frame) {
  return {{"file", frame.in_memory ? nlohmann::json(nullptr)
                                   : nlohmann::json(io::absolute_path(frame.file))},
          {"pages", frame.pages}};
}

nlohmann::json xray_metrics(double nominal_thickness_um, const XrayImageOptions& o,
                            const xray::Exposures& e, const xray::XrayLayer& layer,
                            const xray::XraySettings& s, const nlohmann::json& conversion) {
  const auto& c = layer.counts;
  nlohmann::json m = io::depth_statistics_metrics(layer.depth, s);
  m.update(conversion);
  m.update({{"variance_um2", layer.depth.statistics.variance * um * um},
            {"packing_fraction_mean", layer.packing_fraction_mean},
            {"nominal_thickness_um", nominal_thickness_um},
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

}  // namespace

xray::StackMode stack_mode(const std::string& stack) {
  if (stack == "mean") return xray::StackMode::mean;
  if (stack == "sum") return xray::StackMode::sum;
  throw Error("stack '" + stack + "': mean or sum");
}

AnalyzedImage analyse_exposures(const xray::Exposures& exposures, double nominal_thickness_um,
                                const XrayImageOptions& options,
                                const ResolvedConversion& conversion) {
  check_options(options, nominal_thickness_um);
  AnalyzedImage image;
  image.settings = settings_from(options, nominal_thickness_um, exposures);
  image.layer = xray::analyse_xray_layer(exposures, conversion.conversion, image.settings);
  image.metrics = xray_metrics(nominal_thickness_um, options, exposures, image.layer,
                               image.settings, conversion.record);
  return image;
}

void write_image_analysis(const std::filesystem::path& folder, const AnalyzedImage& image) {
  io::write_json_file(folder / "xray.json", image.metrics);
  const xray::XrayLayer& layer = image.layer;
  analysis::Map2D depth_um = layer.effective_depth;
  for (double& v : depth_um.values) v *= um;
  xray::write_tiff(
      folder / "effective_depth.tif", {xray::to_image(depth_um)},
      {xray::TiffSampleFormat::float32, image.settings.pixel_m, "effective depth [um]"});
  io::write_heatmap_png(folder / "effective_depth.png", layer.effective_depth,
                        {"Effective depth (X-ray)", "effective depth [um]", um});
  io::HeatmapStyle transmission{"Transmission", "transmission [-]", 1.0};
  transmission.max = 1.0;
  io::write_heatmap_png(folder / "transmission.png", layer.transmission, transmission);
  io::write_depth_tables(folder, layer.depth);
}

void warn_about_clamps(const AnalyzedImage& image, const std::string& powder,
                       const std::string& command_name) {
  const auto& c = image.layer.counts;
  if (c.clamped() > 0)
    std::cerr << "spreadsim xray " << command_name << ": " << powder << ": " << c.clamped()
              << " of " << c.pixels
              << " pixels had a transmission outside (0, 1] and were clamped (" << c.not_positive
              << " at or below 0, " << c.above_one << " above 1, " << c.no_reference
              << " with bare <= dark); see xray.json\n";
  if (image.layer.extrapolated_pixels > 0)
    std::cerr << "spreadsim xray " << command_name << ": " << powder << ": "
              << image.layer.extrapolated_pixels
              << " pixels lie deeper than the calibration curve reaches (extrapolated)\n";
}

}  // namespace spreadsim::process
