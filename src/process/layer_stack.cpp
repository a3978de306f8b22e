#include "process/layer_stack.hpp"

#include <numbers>

#include "io/layer_report.hpp"
#include "io/report_files.hpp"

namespace spreadsim::process {

double solid_thickness(const std::vector<analysis::Sphere>& spheres,
                       const analysis::LayerWindow& window) {
  double volume = 0.0;
  for (const analysis::Sphere& s : spheres)
    if (s.centre.x >= window.x0 && s.centre.x < window.x1 && s.centre.y >= window.y0 &&
        s.centre.y < window.y1)
      volume += 4.0 / 3.0 * std::numbers::pi * s.radius * s.radius * s.radius;
  return volume / (window.length() * window.width());
}

nlohmann::json stack_row(int layer, double time_s, const std::vector<analysis::Sphere>& spheres,
                         const analysis::LayerQuality& quality,
                         const analysis::LayerAnalysisSettings& settings) {
  const nlohmann::json numbers = io::layer_metrics(quality, settings);
  return {{"layer", layer},
          {"time_s", time_s},
          {"plate_z_um", settings.window.substrate_z * 1e6},
          {"packing_fraction_mean", numbers["packing_fraction_mean"]},
          {"packing_fraction_std", numbers["packing_fraction_std"]},
          {"mean_layer_height_um", numbers["mean_layer_height_um"]},
          {"coverage", numbers["coverage"]},
          {"solid_um", solid_thickness(spheres, settings.window) * 1e6}};
}

std::vector<nlohmann::json> with_deposits(std::vector<nlohmann::json> rows, double gap_m,
                                          double layer_thickness_m) {
  double below = 0.0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double solid = rows[k]["solid_um"];
    const double nominal_um = (k == 0 ? gap_m : layer_thickness_m) * 1e6;
    rows[k]["deposited_solid_um"] = solid - below;
    rows[k]["deposit_packing"] = (solid - below) / nominal_um;
    below = solid;
  }
  return rows;
}

void write_layers_csv(const std::filesystem::path& file, const std::vector<nlohmann::json>& rows) {
  io::write_rows_csv(
      file,
      {"layer", "time_s", "plate_z_um", "packing_fraction_mean", "packing_fraction_std",
       "mean_layer_height_um", "coverage", "solid_um", "deposited_solid_um", "deposit_packing"},
      rows);
}

}  // namespace spreadsim::process
