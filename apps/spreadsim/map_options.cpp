#include "map_options.hpp"

#include "core/error.hpp"
#include "plot_script.hpp"

namespace spreadsim::cli {

void add_statistics_options(CLI::App* cmd, StatisticsArguments& a) {
  cmd->add_option("--coverage-threshold-um", a.coverage_threshold_um,
                  "Depth above which a pixel counts as covered [um] (default 10)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--sector-deg", a.sector_deg,
                  "Half-angle of the PSD direction sectors [deg] (default 15)")
      ->check(CLI::Range(0.0, 45.0));
  cmd->add_option("--band-per-mm", a.band_per_mm,
                  "Band for the peak wavelength, min,max [1/mm] (default 1,10)")
      ->delimiter(',')
      ->expected(2);
  cmd->add_flag("--hann", a.hann, "Apply a power-preserving Hann window before the FFT");
}

analysis::MapStatisticsSettings statistics_settings(const StatisticsArguments& a) {
  return analysis::statistics_settings(a.coverage_threshold_um, a.sector_deg, a.band_per_mm,
                                       a.hann);
}

void plot_depth_statistics(const std::filesystem::path& folder, const std::string& command_name) {
  run_plot_script("plot_layer.py", "", folder, command_name);
}

}  // namespace spreadsim::cli
