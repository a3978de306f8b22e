#pragma once
// Force and reachable amplitude of every spring set over a frequency range (paper.tex figure
// "force required to oscillate ... at 50 um for each combination of springs"), the bands each set
// serves within the voice coil's limits, the best set per frequency, and the comparison of the
// reach with the amplitudes the high-speed camera measured (table "Validation data for roller
// movement").
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "actuator/spring_sets.hpp"

namespace spreadsim::actuator {

// min, min + step, ... up to max (inclusive within rounding); requires 0 <= min < max, step > 0.
std::vector<double> frequency_grid(double min_hz, double max_hz, double step_hz);

struct SetSummary {
  double stiffness_n_m = 0.0;
  double natural_frequency_hz = 0.0;
  double minimum_force_frequency_hz = 0.0;
  double minimum_force_n = 0.0;  // at the sweep's amplitude
  double preload_force_n = 0.0;
  double amplitude_limit_m = 0.0;
  std::optional<FrequencyBand> continuous_band, intermittent_band;
};

// Frequencies (within the grid) that some set serves, as disjoint bands in ascending order.
std::vector<FrequencyBand> covered_bands(std::vector<FrequencyBand> bands, double min_hz,
                                         double max_hz);

// Consecutive grid frequencies that share a best set.
struct BestSetRun {
  std::size_t set = 0;
  double from_hz = 0.0, to_hz = 0.0;
};
std::vector<BestSetRun> best_set_runs(const std::vector<double>& frequencies_hz,
                                      const std::vector<std::size_t>& best_set);

struct ForceSweep {
  double amplitude_m = 0.0;
  std::vector<double> frequencies_hz;
  std::vector<std::vector<double>> force_n;  // [set][frequency]
  std::vector<std::size_t> best_set;         // least force, per frequency
  std::vector<SetSummary> sets;
  std::vector<FrequencyBand> covered_continuous, covered_intermittent;
};
ForceSweep sweep_force(const ActuatorDesign& design, double amplitude_m,
                       const std::vector<double>& frequencies_hz);
// The set needing the least force for `amplitude_m` at `frequency_hz`: the one to use there.
const SpringSet& least_force_set(const ActuatorDesign& design, double amplitude_m,
                                 double frequency_hz);

// Largest amplitude per set and the best of all sets, within one force limit.
struct ReachCurves {
  std::vector<std::vector<double>> reach_m;  // [set][frequency]
  std::vector<double> best_m;
  std::vector<std::size_t> best_set;
};
struct ReachSweep {
  std::vector<double> frequencies_hz;
  ReachCurves continuous, intermittent;
};
ReachSweep sweep_reach(const ActuatorDesign& design, const std::vector<double>& frequencies_hz);

// One row of the camera validation: target and measured frequency and amplitude.
struct MeasuredMotion {
  double target_frequency_hz = 0.0, measured_frequency_hz = 0.0;
  double target_amplitude_m = 0.0, measured_amplitude_m = 0.0;
};
// Columns f_target_hz, f_real_hz, a_target_um, a_real_um (reference/camera_validation.csv).
std::vector<MeasuredMotion> read_measured_motion(const std::filesystem::path& file);
// The study's camera validation: data/reference/camera_validation.csv.
std::filesystem::path default_measured_motion_file();

// The model's reach at the measured frequency, with the set that reaches furthest.
struct ReachAtMeasurement {
  MeasuredMotion measured;
  double reach_continuous_m = 0.0, reach_intermittent_m = 0.0;
  std::size_t best_continuous_set = 0, best_intermittent_set = 0;
};
std::vector<ReachAtMeasurement> reach_at_measurements(const ActuatorDesign& design,
                                                      const std::vector<MeasuredMotion>& measured);

}  // namespace spreadsim::actuator
