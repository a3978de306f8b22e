#include "process/xray_simulation.hpp"

#include "analysis/effective_depth.hpp"
#include "analysis/grid_limit.hpp"
#include "analysis/map_statistics.hpp"

namespace spreadsim::process {
namespace {

nlohmann::json detector_record(const xray::DetectorSettings& d) {
  return {{"bare_counts", d.bare_counts},
          {"dark_counts", d.dark_counts},
          {"photon_noise", d.photon_noise},
          {"read_noise_counts", d.read_noise_counts},
          {"seed", d.seed}};
}

}  // namespace

analysis::LayerWindow checked_window(const XraySimulationRequest& r) {
  const auto window = analysis::layer_window(r.window_mm, r.substrate_z_mm, r.periodic_width_mm);
  analysis::require_grid_within_limit(window.length(), window.width(), r.pixel_um * 1e-6,
                                      "--pixel-um");
  return window;
}

XraySimulation simulate_xray_images(const std::vector<analysis::Sphere>& spheres,
                                    const XraySimulationRequest& r,
                                    const std::string& command_name) {
  const auto window = checked_window(r);
  const auto conversion = resolve_conversion(r.conversion, command_name);
  XraySimulation s;
  s.effective_depth = analysis::effective_depth_map(spheres, window, r.pixel_um * 1e-6);
  s.images = xray::simulate_exposures(s.effective_depth, conversion.conversion, r.detector);
  s.record = conversion.record;
  s.record.update({{"particles", spheres.size()},
                   {"window_mm", r.window_mm},
                   {"substrate_z_mm", r.substrate_z_mm},
                   {"periodic_width_mm", r.periodic_width_mm},
                   {"pixel_um", r.pixel_um},
                   {"pixels", {s.effective_depth.nx, s.effective_depth.ny}},
                   {"effective_depth_mean_um",
                    analysis::coverage_statistics(s.effective_depth, 0.0).mean * 1e6},
                   {"detector", detector_record(r.detector)}});
  return s;
}

}  // namespace spreadsim::process
