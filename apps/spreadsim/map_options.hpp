#pragma once
// What the commands that make and judge depth maps (analyze, xray analyze, xray simulate)
// share: the options of the statistics (coverage
// threshold, PSD sectors and band, Hann window) and the line plots.
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "analysis/layer_window.hpp"
#include "analysis/map_statistics.hpp"
#include "analysis/sphere.hpp"

namespace spreadsim::cli {

struct StatisticsArguments {
  double coverage_threshold_um = 10.0;
  double sector_deg = 15.0;
  std::vector<double> band_per_mm{1.0, 10.0};
  bool hann = false;
};

// --coverage-threshold-um, --sector-deg, --band-per-mm, --hann, bound to `arguments`.
void add_statistics_options(CLI::App* command, StatisticsArguments& arguments);
// Throws spreadsim::Error for a band with max <= min.
analysis::MapStatisticsSettings statistics_settings(const StatisticsArguments& arguments);

// Runs tools/plot_layer.py on `folder` (CDF and PSD line plots); a missing matplotlib is said on
// stderr, not an error, since the numbers are already written.
void plot_depth_statistics(const std::filesystem::path& folder, const std::string& command_name);

}  // namespace spreadsim::cli
