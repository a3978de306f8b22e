#include <cstdlib>
#include <iostream>

#include "analysis/layer_quality.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "io/layer_report.hpp"
#include "io/particle_state.hpp"
#include "io/run_folder.hpp"
#include "spreadsim/build_info.hpp"

namespace spreadsim::cli {
namespace {

struct AnalyzeArguments {
  std::string state;
  std::vector<double> window_mm;
  double substrate_z_mm = 0.0;
  double thickness_um = 0.0;
  double periodic_width_mm = 0.0;
  double bin_um = 100.0, voxel_um = 2.5, pixel_um = 10.0;
  double coverage_threshold_um = 10.0;
  double sector_deg = 15.0;
  std::vector<double> band_per_mm{1.0, 10.0};
  bool hann = false;
  bool no_plots = false;
  std::string out;
};

analysis::LayerAnalysisSettings settings_from(const AnalyzeArguments& a) {
  analysis::LayerAnalysisSettings s;
  s.window = {a.window_mm[0] * 1e-3, a.window_mm[1] * 1e-3, a.window_mm[2] * 1e-3,
              a.window_mm[3] * 1e-3, a.substrate_z_mm * 1e-3, a.periodic_width_mm * 1e-3};
  if (!(s.window.x1 > s.window.x0) || !(s.window.y1 > s.window.y0))
    throw Error("--window-mm: expected x0,x1,y0,y1 with x1 > x0 and y1 > y0");
  s.packing = {a.bin_um * 1e-6, a.voxel_um * 1e-6};
  s.pixel_m = a.pixel_um * 1e-6;
  if (a.thickness_um > 0.0) s.layer_thickness_m = a.thickness_um * 1e-6;
  s.coverage_threshold_m = a.coverage_threshold_um * 1e-6;
  s.sector_half_angle_deg = a.sector_deg;
  s.band_min_per_m = a.band_per_mm[0] * 1e3;
  s.band_max_per_m = a.band_per_mm[1] * 1e3;
  if (!(s.band_max_per_m > s.band_min_per_m)) throw Error("--band-per-mm: expected min,max with max > min");
  s.hann_window = a.hann;
  return s;
}

void plot(const std::filesystem::path& folder) {
  const std::string script = std::string(build_info::source_dir) + "/tools/plot_layer.py";
  // Debian's interpreter is the one python3-matplotlib installs into; fall back to PATH.
  const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string command = python + " '" + script + "' '" + folder.string() + "' >/dev/null 2>&1";
  if (std::system(command.c_str()) != 0)
    std::cerr << "spreadsim analyze: line plots skipped (needs python3-matplotlib): " << script << "\n";
}

void analyze(const AnalyzeArguments& args) {
  const auto spheres = io::read_spheres(args.state);
  const auto settings = settings_from(args);
  const auto quality = analysis::analyse_layer(spheres, settings);
  const std::filesystem::path out =
      args.out.empty() ? std::filesystem::path(args.state).parent_path() / "analysis"
                       : std::filesystem::path(args.out);
  io::RunFolder folder(out);
  io::write_layer_report(folder.path(), quality, settings,
                         {{"state", std::filesystem::absolute(args.state).string()},
                          {"particles", spheres.size()}});
  if (!args.no_plots) plot(folder.path());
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
      "analyze", "Layer quality of a particle state: packing-fraction field, simulated X-ray maps, PSD");
  cmd->add_option("state", a->state, "Particle state: CSV (id,x,y,z,diameter,...) or a .vtp frame")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--window-mm", a->window_mm, "Evaluation window x0,x1,y0,y1 [mm]")
      ->required()
      ->delimiter(',')
      ->expected(4);
  cmd->add_option("--substrate-z-mm", a->substrate_z_mm, "Height of the substrate [mm] (default 0)");
  cmd->add_option("--thickness-um", a->thickness_um,
                  "Layer thickness for the packing map depth/T [um] (default: the mean layer height)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--periodic-width-mm", a->periodic_width_mm,
                  "Period of y [mm]: spheres crossing it count on both sides (default: not periodic)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--bin-um", a->bin_um, "Packing-field bin size [um] (default 100)")->check(CLI::PositiveNumber);
  cmd->add_option("--voxel-um", a->voxel_um, "Voxel size for the bin volumes [um] (default 2.5)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--pixel-um", a->pixel_um, "Effective-depth pixel size [um] (default 10)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--coverage-threshold-um", a->coverage_threshold_um,
                  "Depth above which a pixel counts as covered [um] (default 10)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--sector-deg", a->sector_deg, "Half-angle of the PSD direction sectors [deg] (default 15)")
      ->check(CLI::Range(0.0, 45.0));
  cmd->add_option("--band-per-mm", a->band_per_mm, "Band for the peak wavelength, min,max [1/mm] (default 1,10)")
      ->delimiter(',')
      ->expected(2);
  cmd->add_flag("--hann", a->hann, "Apply a power-preserving Hann window before the FFT");
  cmd->add_flag("--no-plots", a->no_plots, "Do not run tools/plot_layer.py for the CDF and PSD plots");
  cmd->add_option("--out", a->out, "Folder to write (default: analysis/ beside the state file)");
  cmd->callback([a] { analyze(*a); });
}

}  // namespace spreadsim::cli
