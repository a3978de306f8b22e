#include "actuator/frequency_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "core/csv_table.hpp"
#include "core/data_dir.hpp"
#include "core/error.hpp"
#include "core/format.hpp"

namespace spreadsim::actuator {
namespace {

constexpr double kMicrometre = 1e-6;

SetSummary summarise(const ActuatorDesign& design, const SpringSet& set, double amplitude_m) {
  const Oscillator o = oscillator_of(design, set);
  SetSummary s;
  s.stiffness_n_m = o.stiffness_n_m;
  s.natural_frequency_hz = natural_frequency_hz(o);
  s.minimum_force_frequency_hz = minimum_force_frequency_hz(o);
  s.minimum_force_n = force_amplitude_n(o, s.minimum_force_frequency_hz, amplitude_m);
  s.preload_force_n = preload_force_n(set);
  s.amplitude_limit_m = o.amplitude_limit_m;
  s.continuous_band = force_band(o, amplitude_m, design.motor.continuous_force_n);
  s.intermittent_band = force_band(o, amplitude_m, design.motor.intermittent_force_n);
  return s;
}

std::vector<FrequencyBand> bands_of(const std::vector<SetSummary>& sets, bool continuous) {
  std::vector<FrequencyBand> bands;
  for (const auto& s : sets) {
    const auto& band = continuous ? s.continuous_band : s.intermittent_band;
    if (band) bands.push_back(*band);
  }
  return bands;
}

// Index of the best value per column of a [set][frequency] table.
template <typename Better>
std::vector<std::size_t> best_per_frequency(const std::vector<std::vector<double>>& table,
                                            Better better) {
  if (table.empty()) return {};
  std::vector<std::size_t> best(table.front().size(), 0);
  for (std::size_t j = 0; j < best.size(); ++j)
    for (std::size_t i = 1; i < table.size(); ++i)
      if (better(table[i][j], table[best[j]][j])) best[j] = i;
  return best;
}

ReachCurves reach_curves(const ActuatorDesign& design, const std::vector<double>& frequencies_hz,
                         double force_limit_n) {
  ReachCurves c;
  for (const auto& set : design.sets) {
    const Oscillator o = oscillator_of(design, set);
    auto& row = c.reach_m.emplace_back();
    for (double f : frequencies_hz) row.push_back(reachable_amplitude_m(o, f, force_limit_n));
  }
  c.best_set = best_per_frequency(c.reach_m, std::greater<>());
  for (std::size_t j = 0; j < frequencies_hz.size(); ++j)
    c.best_m.push_back(c.reach_m[c.best_set[j]][j]);
  return c;
}

}  // namespace

std::vector<double> frequency_grid(double min_hz, double max_hz, double step_hz) {
  if (!(min_hz >= 0.0 && max_hz > min_hz))
    throw Error("frequency range: expected 0 <= min < max, got " + format_number(min_hz) + ", " +
                format_number(max_hz));
  if (!(step_hz > 0.0)) throw Error("frequency step must be positive");
  const auto count = static_cast<std::size_t>(std::floor((max_hz - min_hz) / step_hz + 1e-9)) + 1;
  if (count > 10'000'000)
    throw Error("frequency grid of " + std::to_string(count) + " points is too fine");
  std::vector<double> grid(count);
  for (std::size_t i = 0; i < count; ++i) grid[i] = min_hz + static_cast<double>(i) * step_hz;
  return grid;
}

std::vector<FrequencyBand> covered_bands(std::vector<FrequencyBand> bands, double min_hz,
                                         double max_hz) {
  std::sort(bands.begin(), bands.end(),
            [](const FrequencyBand& a, const FrequencyBand& b) { return a.low_hz < b.low_hz; });
  std::vector<FrequencyBand> covered;
  for (FrequencyBand b : bands) {
    b.low_hz = std::max(b.low_hz, min_hz);
    b.high_hz = std::min(b.high_hz, max_hz);
    if (b.low_hz > b.high_hz) continue;
    if (!covered.empty() && b.low_hz <= covered.back().high_hz)
      covered.back().high_hz = std::max(covered.back().high_hz, b.high_hz);
    else
      covered.push_back(b);
  }
  return covered;
}

std::vector<BestSetRun> best_set_runs(const std::vector<double>& frequencies_hz,
                                      const std::vector<std::size_t>& best_set) {
  std::vector<BestSetRun> runs;
  for (std::size_t j = 0; j < frequencies_hz.size(); ++j) {
    if (runs.empty() || runs.back().set != best_set[j])
      runs.push_back({best_set[j], frequencies_hz[j], frequencies_hz[j]});
    runs.back().to_hz = frequencies_hz[j];
  }
  return runs;
}

ForceSweep sweep_force(const ActuatorDesign& design, double amplitude_m,
                       const std::vector<double>& frequencies_hz) {
  if (!(amplitude_m > 0.0)) throw Error("amplitude must be positive");
  ForceSweep sweep;
  sweep.amplitude_m = amplitude_m;
  sweep.frequencies_hz = frequencies_hz;
  for (const auto& set : design.sets) {
    const Oscillator o = oscillator_of(design, set);
    auto& row = sweep.force_n.emplace_back();
    for (double f : frequencies_hz) row.push_back(force_amplitude_n(o, f, amplitude_m));
    sweep.sets.push_back(summarise(design, set, amplitude_m));
  }
  sweep.best_set = best_per_frequency(sweep.force_n, std::less<>());
  const double lo = frequencies_hz.front(), hi = frequencies_hz.back();
  sweep.covered_continuous = covered_bands(bands_of(sweep.sets, true), lo, hi);
  sweep.covered_intermittent = covered_bands(bands_of(sweep.sets, false), lo, hi);
  return sweep;
}

ReachSweep sweep_reach(const ActuatorDesign& design, const std::vector<double>& frequencies_hz) {
  return {frequencies_hz, reach_curves(design, frequencies_hz, design.motor.continuous_force_n),
          reach_curves(design, frequencies_hz, design.motor.intermittent_force_n)};
}

std::vector<MeasuredMotion> read_measured_motion(const std::filesystem::path& file) {
  const CsvTable table = CsvTable::read(file);
  const auto f_target = table.numbers("f_target_hz"), f_real = table.numbers("f_real_hz");
  const auto a_target = table.numbers("a_target_um"), a_real = table.numbers("a_real_um");
  std::vector<MeasuredMotion> rows;
  for (std::size_t r = 0; r < table.row_count(); ++r)
    rows.push_back({f_target[r], f_real[r], a_target[r] * kMicrometre, a_real[r] * kMicrometre});
  return rows;
}

std::vector<ReachAtMeasurement> reach_at_measurements(const ActuatorDesign& design,
                                                      const std::vector<MeasuredMotion>& measured) {
  std::vector<double> frequencies_hz;
  for (const auto& m : measured) frequencies_hz.push_back(m.measured_frequency_hz);
  const ReachSweep reach = sweep_reach(design, frequencies_hz);
  std::vector<ReachAtMeasurement> rows;
  for (std::size_t j = 0; j < measured.size(); ++j)
    rows.push_back({measured[j], reach.continuous.best_m[j], reach.intermittent.best_m[j],
                    reach.continuous.best_set[j], reach.intermittent.best_set[j]});
  return rows;
}

std::filesystem::path default_measured_motion_file() {
  return reference_dir() / "camera_validation.csv";
}

const SpringSet& least_force_set(const ActuatorDesign& design, double amplitude_m,
                                 double frequency_hz) {
  return design.sets[sweep_force(design, amplitude_m, {frequency_hz}).best_set.front()];
}

}  // namespace spreadsim::actuator
