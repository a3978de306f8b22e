// The driven spring-mass-damper of the oscillating roller (paper.tex, eq. "voice coil forces"):
// force amplitude, its minimum at resonance, the bands within a force limit, the reachable
// amplitude, spring stacks, the spring-set file and the shipped example.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "actuator/frequency_sweep.hpp"
#include "core/csv_table.hpp"
#include "core/error.hpp"
#include "spreadsim/build_info.hpp"

namespace spreadsim::actuator {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

Oscillator example_oscillator(double damping_n_s_m) {
  Oscillator o;
  o.moving_mass_kg = 0.2;
  o.stiffness_n_m = 6.4e6;  // f_n = 900.3 Hz
  o.damping_n_s_m = damping_n_s_m;
  return o;
}

TEST(ActuatorOscillator, ForceIsInertialWithoutSpringsAndStaticAtZeroFrequency) {
  Oscillator free = example_oscillator(0.0);
  free.stiffness_n_m = 0.0;
  const double w = kTwoPi * 1000.0;
  EXPECT_NEAR(force_amplitude_n(free, 1000.0, 50e-6), 0.2 * w * w * 50e-6, 1e-12);
  EXPECT_NEAR(force_amplitude_n(example_oscillator(40.0), 0.0, 50e-6), 6.4e6 * 50e-6, 1e-12);
}

TEST(ActuatorOscillator, UndampedForceVanishesAtTheNaturalFrequency) {
  const Oscillator o = example_oscillator(0.0);
  const double f_n = natural_frequency_hz(o);
  EXPECT_NEAR(f_n, std::sqrt(6.4e6 / 0.2) / kTwoPi, 1e-9);
  EXPECT_DOUBLE_EQ(minimum_force_frequency_hz(o), f_n);
  EXPECT_LT(force_amplitude_n(o, f_n, 50e-6), 1e-9 * force_amplitude_n(o, 0.0, 50e-6));
  EXPECT_GT(force_amplitude_n(o, 0.99 * f_n, 50e-6), 1.0);
  EXPECT_GT(force_amplitude_n(o, 1.01 * f_n, 50e-6), 1.0);
}

TEST(ActuatorOscillator, DampedMinimumMatchesTheAnalyticFrequencyAndForce) {
  const Oscillator o = example_oscillator(400.0);  // damping ratio 0.18: a visible shift
  const double amplitude_m = 50e-6;
  double best_hz = 0.0, best_n = INFINITY;
  for (double f = 700.0; f <= 1100.0; f += 1e-3)
    if (const double force = force_amplitude_n(o, f, amplitude_m); force < best_n)
      best_n = force, best_hz = f;
  EXPECT_NEAR(minimum_force_frequency_hz(o), best_hz, 2e-3);
  EXPECT_LT(minimum_force_frequency_hz(o), natural_frequency_hz(o));
  // F_min = A b omega_0 sqrt(1 - zeta^2) with zeta = b / (2 m omega_0).
  const double w0 = kTwoPi * natural_frequency_hz(o), zeta = 400.0 / (2.0 * 0.2 * w0);
  EXPECT_NEAR(best_n, amplitude_m * 400.0 * w0 * std::sqrt(1.0 - zeta * zeta), 1e-9 * best_n);
}

TEST(ActuatorOscillator, BandEdgesNeedExactlyTheForceLimit) {
  const Oscillator o = example_oscillator(40.0);
  const auto band = force_band(o, 50e-6, 30.3);
  ASSERT_TRUE(band);
  EXPECT_NEAR(force_amplitude_n(o, band->low_hz, 50e-6), 30.3, 1e-8);
  EXPECT_NEAR(force_amplitude_n(o, band->high_hz, 50e-6), 30.3, 1e-8);
  EXPECT_LT(band->low_hz, natural_frequency_hz(o));
  EXPECT_GT(band->high_hz, natural_frequency_hz(o));
  EXPECT_GT(force_amplitude_n(o, band->low_hz - 1.0, 50e-6), 30.3);
  EXPECT_GT(force_amplitude_n(o, band->high_hz + 1.0, 50e-6), 30.3);
  // Undamped, the band is omega^2 = omega_0^2 -+ F / (m A).
  const auto undamped = force_band(example_oscillator(0.0), 50e-6, 30.3);
  ASSERT_TRUE(undamped);
  EXPECT_NEAR(undamped->high_hz, std::sqrt((6.4e6 + 30.3 / 50e-6) / 0.2) / kTwoPi, 1e-9);
  EXPECT_NEAR(undamped->low_hz, std::sqrt((6.4e6 - 30.3 / 50e-6) / 0.2) / kTwoPi, 1e-9);
}

TEST(ActuatorOscillator, BandStartsAtZeroWhenTheStaticForceFitsAndIsAbsentBelowTheMinimum) {
  const auto soft = force_band(example_oscillator(40.0), 1e-6, 30.3);  // k A = 6.4 N < 30.3 N
  ASSERT_TRUE(soft);
  EXPECT_EQ(soft->low_hz, 0.0);
  Oscillator lossy = example_oscillator(2000.0);
  const double minimum_n = force_amplitude_n(lossy, minimum_force_frequency_hz(lossy), 50e-6);
  EXPECT_FALSE(force_band(lossy, 50e-6, 0.99 * minimum_n));
  EXPECT_TRUE(force_band(lossy, 50e-6, 1.01 * minimum_n));
  lossy.amplitude_limit_m = 40e-6;
  EXPECT_FALSE(force_band(lossy, 50e-6, 95.7));
}

TEST(ActuatorOscillator, ReachNeedsExactlyTheForceLimitAndGrowsWithIt) {
  Oscillator o = example_oscillator(40.0);
  for (double f : {200.0, 700.0, 900.0, 1250.0}) {
    const double reach_m = reachable_amplitude_m(o, f, 30.3);
    EXPECT_NEAR(force_amplitude_n(o, f, reach_m), 30.3, 1e-9) << f;
    EXPECT_NEAR(reachable_amplitude_m(o, f, 95.7) / reach_m, 95.7 / 30.3, 1e-12) << f;
  }
  o.amplitude_limit_m = 100e-6;
  EXPECT_EQ(reachable_amplitude_m(o, natural_frequency_hz(o), 30.3), 100e-6);
}

TEST(ActuatorSpringSets, StacksCombineInSeriesAndParallel) {
  EXPECT_EQ(side_stiffness_n_m({}), 0.0);
  EXPECT_DOUBLE_EQ(side_stiffness_n_m({{1.6e6, 2}}), 3.2e6);
  EXPECT_DOUBLE_EQ(side_stiffness_n_m({{1.6e6, 1}, {1.6e6, 1}}), 0.8e6);
  EXPECT_DOUBLE_EQ(side_stiffness_n_m({{1.6e6, 3}, {1.6e6, 3}}), 2.4e6);
  EXPECT_DOUBLE_EQ(side_stiffness_n_m({{1e6, 1}, {3e6, 1}}), 0.75e6);
  SpringSet set;
  set.stack = {{1.6e6, 2}};
  set.preload_m = 0.25e-3;
  EXPECT_DOUBLE_EQ(total_stiffness_n_m(set), 6.4e6);  // both sides push
  EXPECT_DOUBLE_EQ(preload_force_n(set), 800.0);
}

ActuatorDesign design_from(const std::string& text) {
  return read_actuator_design(ConfigDocument::from_string(text, "sets.toml"));
}

const std::string kMinimalDesign =
    "[oscillator]\nmoving_mass_g = 200.0\ndamping_n_s_m = 40.0\npreload_mm = 0.25\n"
    "[motor]\ncontinuous_force_n = 30.3\nintermittent_force_n = 95.7\nstroke_mm = 12.7\n";

TEST(ActuatorSpringSets, ReadsSetsWithDefaultsAndOverrides) {
  const auto d =
      design_from(kMinimalDesign +
                  "[[spring_sets]]\nname = \"none\"\n"
                  "[[spring_sets]]\nname = \"C\"\npreload_mm = 0.5\ndamping_n_s_m = 10.0\n"
                  "stack = [{ rate_n_mm = 1600.0, parallel = 2 }]\n");
  ASSERT_EQ(d.sets.size(), 2u);
  EXPECT_DOUBLE_EQ(d.moving_mass_kg, 0.2);
  EXPECT_TRUE(d.sets[0].stack.empty());
  EXPECT_DOUBLE_EQ(d.sets[0].damping_n_s_m, 40.0);
  EXPECT_DOUBLE_EQ(d.sets[1].preload_m, 0.5e-3);
  EXPECT_DOUBLE_EQ(d.sets[1].damping_n_s_m, 10.0);
  EXPECT_DOUBLE_EQ(total_stiffness_n_m(d.sets[1]), 6.4e6);
  EXPECT_DOUBLE_EQ(oscillator_of(d, d.sets[1]).amplitude_limit_m, 0.5e-3);
  EXPECT_DOUBLE_EQ(oscillator_of(d, d.sets[0]).amplitude_limit_m, 6.35e-3);  // half the stroke
}

std::string config_error(const std::string& text) {
  try {
    design_from(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ActuatorSpringSets, MistakesNameLineAndKey) {
  const std::string set = "[[spring_sets]]\nname = \"C\"\n";
  EXPECT_NE(config_error(kMinimalDesign + set + "stack = [{ rate_n_mm = 1600.0, paralel = 2 }]\n")
                .find("sets.toml:11: key 'spring_sets[0].stack[0].paralel': unknown key"),
            std::string::npos);
  EXPECT_NE(config_error(kMinimalDesign + set + "stack = [{ rate_n_mm = -1.0 }]\n")
                .find("must be positive"),
            std::string::npos);
  EXPECT_NE(config_error(kMinimalDesign + set + set).find("'spring_sets[1].name': appears twice"),
            std::string::npos);
  EXPECT_NE(
      config_error(kMinimalDesign + "[[spring_sets]]\nname = \"C 2\"\n").find("letters, digits"),
      std::string::npos);
  EXPECT_NE(config_error(kMinimalDesign + set + "preload_mm = 0.0\nstack = [{ rate_n_mm = 1.0 }]\n")
                .find("both sides must stay compressed"),
            std::string::npos);
  EXPECT_NE(config_error(kMinimalDesign).find("at least one [[spring_sets]]"), std::string::npos);
  EXPECT_NE(config_error("[oscillator]\nmoving_mass_g = 200.0\n" + set)
                .find("'motor.continuous_force_n'"),
            std::string::npos);
}

std::filesystem::path example_file() {
  return std::filesystem::path(build_info::source_dir) / "scenarios/actuator/spring_sets.toml";
}

// The value of `item` in reference/experiment_setup.csv.
double experiment_setup(const std::string& item) {
  const auto table =
      CsvTable::read(std::filesystem::path(build_info::reference_dir) / "experiment_setup.csv");
  const auto items = table.texts("item"), values = table.texts("value");
  for (std::size_t r = 0; r < items.size(); ++r)
    if (items[r] == item) return std::stod(values[r]);
  throw Error("experiment_setup.csv: no " + item);
}

TEST(ActuatorSpringSets, ExampleUsesTheStudysVoiceCoilLimits) {
  const auto d = read_actuator_design(example_file());
  EXPECT_DOUBLE_EQ(d.motor.continuous_force_n, experiment_setup("vcm_max_continuous_force"));
  EXPECT_DOUBLE_EQ(d.motor.intermittent_force_n, experiment_setup("vcm_max_intermittent_force"));
  EXPECT_DOUBLE_EQ(d.motor.stroke_m, 1e-3 * experiment_setup("vcm_stroke"));
}

TEST(ActuatorSpringSets, ExampleCoversTheStudysBandWithinTheIntermittentLimit) {
  // paper.tex: the spring combinations cover "a frequency band up to around 1300 Hz" at 50 um.
  const auto d = read_actuator_design(example_file());
  const auto sweep = sweep_force(d, 50e-6, frequency_grid(0.0, 1300.0, 1.0));
  ASSERT_EQ(sweep.covered_intermittent.size(), 1u);
  EXPECT_EQ(sweep.covered_intermittent[0].low_hz, 0.0);
  EXPECT_EQ(sweep.covered_intermittent[0].high_hz, 1300.0);
  EXPECT_GT(sweep.covered_continuous.size(), 1u);  // the continuous limit leaves gaps
  for (std::size_t i = 1; i < sweep.sets.size(); ++i)
    EXPECT_GT(sweep.sets[i].natural_frequency_hz, sweep.sets[i - 1].natural_frequency_hz);
}

TEST(ActuatorSweep, BestSetHasTheLeastForceAndCoverageMergesBands) {
  const auto d = read_actuator_design(example_file());
  const auto sweep = sweep_force(d, 50e-6, frequency_grid(50.0, 1500.0, 5.0));
  for (std::size_t j = 0; j < sweep.frequencies_hz.size(); ++j)
    for (std::size_t i = 0; i < d.sets.size(); ++i)
      EXPECT_LE(sweep.force_n[sweep.best_set[j]][j], sweep.force_n[i][j]);
  const auto merged =
      covered_bands({{300, 500}, {100, 200}, {150, 250}, {600, 2000}}, 120.0, 1000.0);
  ASSERT_EQ(merged.size(), 3u);
  EXPECT_EQ(merged[0].low_hz, 120.0);
  EXPECT_EQ(merged[0].high_hz, 250.0);
  EXPECT_EQ(merged[2].high_hz, 1000.0);
  const auto runs = best_set_runs({1, 2, 3, 4}, {0, 0, 2, 2});
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[1].set, 2u);
  EXPECT_EQ(runs[1].from_hz, 3.0);
  EXPECT_THROW(frequency_grid(100.0, 50.0, 1.0), Error);
}

TEST(ActuatorSweep, ReachAtTheCameraMeasurementsIsTheBestSetsReach) {
  const auto d = read_actuator_design(example_file());
  const auto measured = read_measured_motion(std::filesystem::path(build_info::reference_dir) /
                                             "camera_validation.csv");
  ASSERT_EQ(measured.size(), 19u);
  EXPECT_DOUBLE_EQ(measured[0].measured_frequency_hz, 204.0);
  EXPECT_DOUBLE_EQ(measured[0].measured_amplitude_m, 72e-6);
  const auto rows = reach_at_measurements(d, measured);
  for (const auto& r : rows) {
    double continuous_m = 0.0, intermittent_m = 0.0;
    for (const auto& set : d.sets) {
      const Oscillator o = oscillator_of(d, set);
      continuous_m =
          std::max(continuous_m, reachable_amplitude_m(o, r.measured.measured_frequency_hz, 30.3));
      intermittent_m = std::max(intermittent_m,
                                reachable_amplitude_m(o, r.measured.measured_frequency_hz, 95.7));
    }
    EXPECT_DOUBLE_EQ(r.reach_continuous_m, continuous_m) << r.measured.measured_frequency_hz;
    EXPECT_DOUBLE_EQ(r.reach_intermittent_m, intermittent_m) << r.measured.measured_frequency_hz;
  }
}

}  // namespace
}  // namespace spreadsim::actuator
