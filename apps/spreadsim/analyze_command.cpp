#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "analysis/grid_limit.hpp"
#include "analysis/layer_quality.hpp"
#include "analysis/layer_window.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "io/layer_report.hpp"
#include "io/particle_state.hpp"
#include "io/run_folder.hpp"
#include "map_options.hpp"

namespace spreadsim::cli {
namespace {

struct AnalyzeArguments {
  std::string state;
  std::vector<double> window_mm;
  double substrate_z_mm = 0.0;
  double thickness_um = 0.0;
  double periodic_width_mm = 0.0;
  double bin_um = 100.0, voxel_um = 2.5, pixel_um = 10.0;
  StatisticsArguments statistics;
  bool no_plots = false;
  std::string out;
};

analysis::LayerAnalysisSettings settings_from(const AnalyzeArguments& a) {
  analysis::LayerAnalysisSettings s;
  s.window = analysis::layer_window(a.window_mm, a.substrate_z_mm, a.periodic_width_mm);
  static_cast<analysis::MapStatisticsSettings&>(s) = statistics_settings(a.statistics);
  s.packing = {a.bin_um * 1e-6, a.voxel_um * 1e-6};
  s.pixel_m = a.pixel_um * 1e-6;
  if (a.thickness_um > 0.0) s.layer_thickness_m = a.thickness_um * 1e-6;
  return s;
}

// The bins a window holds are whole: a size that does not divide it is adjusted, and said so.
nlohmann::json bins_used(const analysis::PackingField& field, double requested_m) {
  const double bx = field.packing_fraction.pixel_x_m, by = field.packing_fraction.pixel_y_m;
  if (std::abs(bx - requested_m) > 1e-9 * requested_m ||
      std::abs(by - requested_m) > 1e-9 * requested_m)
    std::cerr << "spreadsim analyze: --bin-um " << format_number(requested_m * 1e6)
              << " does not divide the window; bins of " << format_number(bx * 1e6) << " x "
              << format_number(by * 1e6) << " um are used\n";
  return {bx * 1e6, by * 1e6};
}

void analyze(const AnalyzeArguments& args) {
  const auto settings = settings_from(args);
  const auto& w = settings.window;
  analysis::require_grid_within_limit(w.length(), w.width(), settings.pixel_m, "--pixel-um");
  analysis::require_grid_within_limit(w.length(), w.width(), settings.packing.voxel_m,
                                      "--voxel-um");
  const auto spheres = io::read_spheres(args.state);
  analysis::require_particles_in(spheres, settings.window, args.state);
  const auto quality = analysis::analyse_layer(spheres, settings);
  const nlohmann::json bins_um = bins_used(quality.field, settings.packing.bin_m);
  const std::filesystem::path out =
      args.out.empty() ? std::filesystem::path(args.state).parent_path() / "analysis"
                       : std::filesystem::path(args.out);
  io::RunFolder folder(out);
  io::write_layer_report(folder.path(), quality, settings,
                         {{"state", std::filesystem::absolute(args.state).string()},
                          {"particles", spheres.size()},
                          {"bin_um_used", bins_um}});
  if (!args.no_plots) plot_depth_statistics(folder.path(), "analyze");
  folder.commit();
  const auto m = io::layer_metrics(quality, settings);
  std::cout << "analysis folder: " << out.string() << "\n";
  for (const char* key : {"packing_fraction_mean", "packing_fraction_std", "mean_layer_height_um",
                          "coverage", "effective_depth_mean_um", "psd_peak_wavelength_mm_spreading",
                          "psd_peak_wavelength_mm_transverse"})
    std::cout << key << ": " << m[key] << "\n";
}

}  // namespace

void add_analyze_command(CLI::App& app) {
  auto a = std::make_shared<AnalyzeArguments>();
  CLI::App* cmd = app.add_subcommand(
      "analyze",
      "Layer quality of a particle state: packing-fraction field, simulated X-ray maps, PSD");
  cmd->add_option("state", a->state, "Particle state: CSV (id,x,y,z,diameter,...) or a .vtp frame")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--window-mm", a->window_mm, "Evaluation window x0,x1,y0,y1 [mm]")
      ->required()
      ->delimiter(',')
      ->expected(4);
  cmd->add_option("--substrate-z-mm", a->substrate_z_mm,
                  "Height of the substrate [mm] (default 0)");
  cmd->add_option(
         "--thickness-um", a->thickness_um,
         "Layer thickness for the packing map depth/T [um] (default: the mean layer height)")
      ->check(CLI::PositiveNumber);
  cmd->add_option(
         "--periodic-width-mm", a->periodic_width_mm,
         "Period of y [mm]: spheres crossing it count on both sides (default: not periodic)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--bin-um", a->bin_um, "Packing-field bin size [um] (default 100)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--voxel-um", a->voxel_um, "Voxel size for the bin volumes [um] (default 2.5)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--pixel-um", a->pixel_um, "Effective-depth pixel size [um] (default 10)")
      ->check(CLI::PositiveNumber);
  add_statistics_options(cmd, a->statistics);
  cmd->add_flag("--no-plots", a->no_plots,
                "Do not run tools/plot_layer.py for the CDF and PSD plots");
  cmd->add_option("--out", a->out, "Folder to write (default: analysis/ beside the state file)");
  cmd->callback([a] { analyze(*a); });
}

}  // namespace spreadsim::cli
