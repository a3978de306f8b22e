#include "io/layer_report.hpp"

#include "io/heatmap_png.hpp"
#include "io/map_report.hpp"
#include "io/report_files.hpp"

namespace spreadsim::io {
namespace {

constexpr double um = 1e6, mm = 1e3;

void write_field_csv(const std::filesystem::path& folder, const analysis::PackingField& f) {
  CsvFile csv(folder / "packing_field.csv", "x_mm,y_mm,bin_height_um,packing_fraction");
  const auto& h = f.bin_height;
  for (std::size_t iy = 0; iy < h.ny; ++iy)
    for (std::size_t ix = 0; ix < h.nx; ++ix)
      csv.row({h.centre_x(ix) * mm, h.centre_y(iy) * mm, h.at(ix, iy) * um,
               f.packing_fraction.at(ix, iy)});
}

void write_maps_csv(const std::filesystem::path& folder, const analysis::LayerQuality& q) {
  CsvFile csv(folder / "effective_depth.csv",
              "x_mm,y_mm,effective_depth_um,top_surface_um,packing_fraction");
  const auto& d = q.effective_depth;
  for (std::size_t iy = 0; iy < d.ny; ++iy)
    for (std::size_t ix = 0; ix < d.nx; ++ix)
      csv.row({d.centre_x(ix) * mm, d.centre_y(iy) * mm, d.at(ix, iy) * um,
               q.top_surface.at(ix, iy) * um, q.packing_map.at(ix, iy)});
}

void write_pictures(const std::filesystem::path& folder, const analysis::LayerQuality& q) {
  write_heatmap_png(folder / "layer_top.png", q.top_surface,
                    {"Top surface of the layer", "height above substrate [um]", um});
  HeatmapStyle packing{"Packing fraction per bin", "packing fraction [-]", 1.0};
  packing.min = 0.0;
  write_heatmap_png(folder / "packing_field.png", q.field.packing_fraction, packing);
  write_heatmap_png(folder / "effective_depth.png", q.effective_depth,
                    {"Effective depth (simulated X-ray)", "effective depth [um]", um});
}

}  // namespace

nlohmann::json layer_metrics(const analysis::LayerQuality& q,
                             const analysis::LayerAnalysisSettings& s) {
  const auto& f = q.field;
  const auto& w = s.window;
  nlohmann::json metrics = {
      {"packing_fraction_mean", f.mean},
      {"packing_fraction_std", f.std},
      {"packing_fraction_min", f.min},
      {"packing_fraction_max", f.max},
      {"mean_layer_height_um", f.mean_layer_height_m * um},
      {"bins", {f.bin_height.nx, f.bin_height.ny}},
      {"bin_size_um", {f.bin_height.pixel_x_m * um, f.bin_height.pixel_y_m * um}},
      {"voxel_um", s.packing.voxel_m * um},
      {"pixel_um", {q.effective_depth.pixel_x_m * um, q.effective_depth.pixel_y_m * um}},
      {"effective_depth_variance_um2", q.depth.statistics.variance * um * um},
      {"layer_thickness_um", q.layer_thickness_m * um},
      {"packing_map_mean",
       q.layer_thickness_m > 0 ? q.depth.statistics.mean / q.layer_thickness_m : 0.0},
      {"window_mm", {w.x0 * mm, w.x1 * mm, w.y0 * mm, w.y1 * mm}},
      {"substrate_z_mm", w.substrate_z * mm},
      {"periodic_width_mm", w.periodic_width * mm}};
  metrics.update(depth_statistics_metrics(q.depth, s));
  return metrics;
}

void write_layer_report(const std::filesystem::path& folder, const analysis::LayerQuality& q,
                        const analysis::LayerAnalysisSettings& s, nlohmann::json extra) {
  nlohmann::json metrics = layer_metrics(q, s);
  if (extra.is_object()) metrics.update(extra);
  write_json_file(folder / "layer.json", metrics);
  write_field_csv(folder, q.field);
  write_maps_csv(folder, q);
  write_depth_tables(folder, q.depth);
  write_pictures(folder, q);
}

}  // namespace spreadsim::io
