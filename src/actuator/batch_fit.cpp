#include "actuator/batch_fit.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/csv_table.hpp"
#include "core/error.hpp"

namespace spreadsim::actuator {
namespace {

namespace fs = std::filesystem;
constexpr const char* kTargetsFile = "targets.csv";
constexpr double kMicrometre = 1e-6;

struct Target {
  double frequency_hz = 0.0, amplitude_m = 0.0;
};

std::vector<std::string> trace_names(const fs::path& folder) {
  if (!fs::is_directory(folder)) throw Error(folder.string() + ": not a folder");
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && entry.path().extension() == ".csv" && name != kTargetsFile)
      names.push_back(name);
  }
  if (names.empty()) throw Error(folder.string() + ": no traces (*.csv)");
  std::sort(names.begin(), names.end());
  return names;
}

std::map<std::string, Target> read_targets(const fs::path& folder,
                                           const std::vector<std::string>& traces) {
  std::map<std::string, Target> targets;
  const fs::path file = folder / kTargetsFile;
  if (!fs::exists(file)) return targets;
  const CsvTable table = CsvTable::read(file);
  const auto names = table.texts("trace");
  const auto frequency_hz = table.numbers("f_target_hz"),
             amplitude_um = table.numbers("a_target_um");
  for (std::size_t r = 0; r < table.row_count(); ++r) {
    if (std::find(traces.begin(), traces.end(), names[r]) == traces.end())
      throw Error(table.where(r) + ": no trace file '" + names[r] + "' in the folder");
    if (!(frequency_hz[r] > 0.0 && amplitude_um[r] > 0.0))
      throw Error(table.where(r) + ": targets must be positive");
    if (!targets.emplace(names[r], Target{frequency_hz[r], amplitude_um[r] * kMicrometre}).second)
      throw Error(table.where(r) + ": trace '" + names[r] + "' is listed twice");
  }
  return targets;
}

}  // namespace

SineFit fit_trace_file(const fs::path& file) {
  const Trace trace = read_trace(file);
  try {
    return fit_sine(trace);
  } catch (const Error& e) {
    throw Error(file.string() + ": " + e.what());
  }
}

std::vector<BatchFit> fit_folder(const fs::path& folder) {
  const auto traces = trace_names(folder);
  const auto targets = read_targets(folder, traces);
  std::vector<BatchFit> rows;
  for (const auto& name : traces) {
    BatchFit row;
    row.trace = name;
    row.fit = fit_trace_file(folder / name);
    if (const auto it = targets.find(name); it != targets.end()) {
      row.target_frequency_hz = it->second.frequency_hz;
      row.target_amplitude_m = it->second.amplitude_m;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

double error_pct(double value, double target) {
  return 100.0 * std::abs(value - target) / target;
}

}  // namespace spreadsim::actuator
