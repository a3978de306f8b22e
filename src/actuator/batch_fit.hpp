#pragma once
// Fits a folder of encoder traces and compares them with their targets: the study's validation
// table of target versus real frequency and amplitude with errors in percent (paper.tex, table
// "Validation data for roller movement").
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "actuator/sine_fit.hpp"

namespace spreadsim::actuator {

struct BatchFit {
  std::string trace;  // file name inside the folder
  std::optional<double> target_frequency_hz, target_amplitude_m;
  SineFit fit;
};

// Reads and fits one trace; errors name the file.
SineFit fit_trace_file(const std::filesystem::path& file);

// Every *.csv in `folder` but targets.csv, in name order. Targets come from `folder/targets.csv`
// (columns trace, f_target_hz, a_target_um) when it exists; a trace it does not list has none.
std::vector<BatchFit> fit_folder(const std::filesystem::path& folder);

// |value - target| / target in percent, as the study's table gives it.
double error_pct(double value, double target);

}  // namespace spreadsim::actuator
