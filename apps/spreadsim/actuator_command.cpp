// `spreadsim actuator`: the oscillating-roller actuator of the reference study's testbed
// (paper.tex, "Mechanized Spreading Testbed"): force per spring set, reachable amplitude,
// controller sampling and sine fits of encoder traces.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <iostream>
#include <limits>
#include <numbers>

#include "actuator/actuator_report.hpp"
#include "actuator/batch_fit.hpp"
#include "actuator/frequency_sweep.hpp"
#include "actuator/sampling.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "io/run_folder.hpp"
#include "plot_script.hpp"

namespace spreadsim::cli {
namespace {

namespace fs = std::filesystem;
using namespace spreadsim::actuator;

constexpr double kMicrometre = 1e-6;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string default_spring_sets() {
  return default_spring_sets_file().string();
}
std::string default_measurements() {
  return default_measured_motion_file().string();
}

struct OutputOptions {
  std::string out;
  bool no_plots = false;
};

void add_output_options(CLI::App* cmd, OutputOptions& o, const std::string& files) {
  cmd->add_option("--out", o.out, "Folder to write " + files + " (default: print only)");
  cmd->add_flag("--no-plots", o.no_plots, "Do not run tools/plot_actuator.py for the PNG plots");
}

// Writes the files into a folder that appears only when complete, with the plots of `mode`.
template <typename Write>
void write_outputs(const OutputOptions& o, const std::string& mode, Write write) {
  if (o.out.empty()) return;
  io::RunFolder folder(o.out);
  write(folder.path());
  if (!o.no_plots) run_plot_script("plot_actuator.py", mode, folder.path(), "actuator");
  folder.commit();
  std::cout << "output folder: " << o.out << "\n";
}

std::string band_text(const std::optional<FrequencyBand>& band) {
  if (!band) return "none";
  char text[48];
  std::snprintf(text, sizeof text, "%.0f-%.0f", band->low_hz, band->high_hz);
  return text;
}

std::string bands_text(const std::vector<FrequencyBand>& bands) {
  std::string text;
  for (const auto& b : bands) text += (text.empty() ? "" : ", ") + band_text(b);
  return text.empty() ? "none" : text;
}

void print_keys(const nlohmann::json& numbers, std::initializer_list<const char*> keys) {
  for (const char* key : keys) std::cout << key << ": " << numbers.at(key) << "\n";
}

struct SweepArguments {
  std::string spring_sets = default_spring_sets();
  std::vector<double> frequency_hz{50.0, 1500.0};
  double step_hz = 1.0;
  OutputOptions output;
};

void add_sweep_options(CLI::App* cmd, SweepArguments& a) {
  cmd->add_option("spring_sets", a.spring_sets,
                  "Spring-set TOML file (default: scenarios/actuator/spring_sets.toml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--frequency-hz", a.frequency_hz, "Sweep range min,max [Hz] (default 50,1500)")
      ->delimiter(',')
      ->expected(2);
  cmd->add_option("--step-hz", a.step_hz, "Sweep step [Hz] (default 1)")
      ->check(CLI::PositiveNumber);
}

std::vector<double> grid_of(const SweepArguments& a) {
  return frequency_grid(a.frequency_hz[0], a.frequency_hz[1], a.step_hz);
}

void print_design(const ActuatorDesign& d) {
  std::printf(
      "spring sets: %s\nmoving mass %.4g g, voice coil %.4g N continuous, %.4g N intermittent\n",
      d.source.c_str(), d.moving_mass_kg * 1e3, d.motor.continuous_force_n,
      d.motor.intermittent_force_n);
}

void force(const SweepArguments& a, double amplitude_um) {
  const ActuatorDesign design = read_actuator_design(a.spring_sets);
  const ForceSweep sweep = sweep_force(design, amplitude_um * kMicrometre, grid_of(a));
  print_design(design);
  std::printf("force amplitude at %.4g um\n%-10s %12s %10s %11s %16s %16s\n", amplitude_um, "set",
              "k_T [N/mm]", "f_n [Hz]", "F_min [N]", "band cont. [Hz]", "band int. [Hz]");
  for (std::size_t i = 0; i < design.sets.size(); ++i) {
    const SetSummary& s = sweep.sets[i];
    std::printf("%-10s %12.1f %10.1f %11.3g %16s %16s\n", design.sets[i].name.c_str(),
                s.stiffness_n_m * 1e-3, s.natural_frequency_hz, s.minimum_force_n,
                band_text(s.continuous_band).c_str(), band_text(s.intermittent_band).c_str());
  }
  std::printf(
      "covered within the continuous limit [Hz]: %s\ncovered within the intermittent limit [Hz]: "
      "%s\n",
      bands_text(sweep.covered_continuous).c_str(), bands_text(sweep.covered_intermittent).c_str());
  write_outputs(a.output, "force",
                [&](const fs::path& folder) { write_force_report(folder, design, sweep); });
}

// The model's reach at each measured frequency, printed beside the measured amplitude.
std::vector<ReachAtMeasurement> compare_with(const ActuatorDesign& design,
                                             const std::string& measurements) {
  if (measurements == "none") return {};
  if (measurements == default_measurements() && !fs::exists(measurements)) {
    std::cerr << "spreadsim actuator reach: no measurements compared (" << measurements
              << " not found)\n";
    return {};
  }
  const auto compared = reach_at_measurements(design, read_measured_motion(measurements));
  std::printf("measured: %s\n%9s %9s %9s %15s %15s  %s\n", measurements.c_str(), "f [Hz]",
              "A target", "A real", "reach cont. um", "reach int. um", "best set (cont.)");
  for (const auto& r : compared)
    std::printf("%9.0f %9.0f %9.0f %15.1f %15.1f  %s\n", r.measured.measured_frequency_hz,
                r.measured.target_amplitude_m / kMicrometre,
                r.measured.measured_amplitude_m / kMicrometre, r.reach_continuous_m / kMicrometre,
                r.reach_intermittent_m / kMicrometre,
                design.sets[r.best_continuous_set].name.c_str());
  return compared;
}

void reach(const SweepArguments& a, const std::string& measurements) {
  const ActuatorDesign design = read_actuator_design(a.spring_sets);
  const ReachSweep sweep = sweep_reach(design, grid_of(a));
  print_design(design);
  const auto compared = compare_with(design, measurements);
  write_outputs(a.output, "reach", [&](const fs::path& folder) {
    write_reach_report(folder, design, sweep, compared);
  });
}

struct SampleArguments {
  double frequency_hz = 1000.0, rate_sa_s = 8000.0, amplitude_um = 25.0;
  double resolution_um = 1.25, noise_um = 0.0, duration_s = 0.0, phase_deg = 0.0;
  unsigned seed = 1;
  OutputOptions output;
};

void sample(const SampleArguments& a) {
  const SineWave wave{a.frequency_hz, a.amplitude_um * kMicrometre,
                      a.phase_deg * std::numbers::pi / 180.0, 0.0};
  const EncoderModel encoder{a.rate_sa_s, a.resolution_um * kMicrometre, a.noise_um * kMicrometre,
                             a.seed};
  const SamplingErrors errors =
      sampling_errors(a.frequency_hz, a.rate_sa_s, wave.amplitude_m, encoder.resolution_m);
  const double duration_s = a.duration_s > 0.0 ? a.duration_s : 2.0 / a.frequency_hz;
  const Trace samples = sample_sine(wave, encoder, duration_s);
  print_keys(sampling_json(wave, encoder, errors),
             {"frequency_hz", "rate_sa_s", "amplitude_um", "samples_per_period",
              "zero_order_hold_worst_um", "linear_interpolation_worst_um",
              "zero_order_hold_lag_deg", "quantisation_worst_um", "surface_speed_mm_s"});
  write_outputs(a.output, "sample", [&](const fs::path& folder) {
    write_sampling_report(folder, wave, encoder, errors, samples);
  });
}

struct FitArguments {
  std::string trace, batch;
  OutputOptions output;
};

// A number with `decimals` digits, or "-" where there is none (no target).
std::string cell(double value, int decimals) {
  if (std::isnan(value)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

void fit_batch(const FitArguments& a) {
  const auto rows = fit_folder(a.batch);
  std::printf("%-24s %10s %10s %8s %10s %10s %8s\n", "trace", "f target", "f fit", "err %",
              "A target", "A fit um", "err %");
  for (const auto& r : rows) {
    const double f_target = r.target_frequency_hz.value_or(kNaN);
    const double a_target_um = r.target_amplitude_m.value_or(kNaN) / kMicrometre;
    const double a_fit_um = r.fit.amplitude_m / kMicrometre;
    std::printf(
        "%-24s %10s %10.2f %8s %10s %10.2f %8s\n", r.trace.c_str(), cell(f_target, 1).c_str(),
        r.fit.frequency_hz, cell(error_pct(r.fit.frequency_hz, f_target), 2).c_str(),
        cell(a_target_um, 1).c_str(), a_fit_um, cell(error_pct(a_fit_um, a_target_um), 2).c_str());
  }
  write_outputs(a.output, "batch",
                [&](const fs::path& folder) { write_batch_report(folder, rows); });
}

void fit(const FitArguments& a) {
  if (a.trace.empty() == a.batch.empty())
    throw Error("actuator fit: give either a trace file or --batch DIR");
  if (!a.batch.empty()) return fit_batch(a);
  const SineFit result = fit_trace_file(a.trace);
  print_keys(fit_json(result),
             {"frequency_hz", "frequency_std_hz", "amplitude_um", "amplitude_std_um", "phase_rad",
              "offset_um", "residual_rms_um", "surface_speed_mm_s", "samples"});
  write_outputs(a.output, "fit", [&](const fs::path& folder) {
    write_fit_report(folder, read_trace(a.trace), result);
  });
}

void add_force(CLI::App* parent) {
  auto a = std::make_shared<SweepArguments>();
  auto amplitude_um = std::make_shared<double>(50.0);
  CLI::App* cmd = parent->add_subcommand("force",
                                         "Voice-coil force over frequency per spring set, natural "
                                         "frequencies, bands within the limits");
  add_sweep_options(cmd, *a);
  cmd->add_option("--amplitude-um", *amplitude_um, "Oscillation amplitude [um] (default 50)")
      ->check(CLI::PositiveNumber);
  add_output_options(cmd, a->output,
                     "force_vs_frequency.csv, spring_sets.json, force_vs_frequency.png");
  cmd->callback([a, amplitude_um] { force(*a, *amplitude_um); });
}

void add_reach(CLI::App* parent) {
  auto a = std::make_shared<SweepArguments>();
  auto measurements = std::make_shared<std::string>(default_measurements());
  CLI::App* cmd = parent->add_subcommand(
      "reach",
      "Largest amplitude within the voice-coil limits per frequency, against measured amplitudes");
  add_sweep_options(cmd, *a);
  cmd->add_option("--measured", *measurements,
                  "Measured amplitudes, columns f_target_hz,f_real_hz,a_target_um,a_real_um "
                  "(default: data/reference/camera_validation.csv; none: skip)");
  add_output_options(cmd, a->output, "reach.csv, reach.json, reach_vs_measured.csv, reach.png");
  cmd->callback([a, measurements] { reach(*a, *measurements); });
}

void add_sample(CLI::App* parent) {
  auto a = std::make_shared<SampleArguments>();
  CLI::App* cmd = parent->add_subcommand(
      "sample",
      "Controller sampling of a sine: samples per period, worst hold and interpolation errors");
  cmd->add_option("--frequency-hz", a->frequency_hz, "Oscillation frequency [Hz] (default 1000)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--rate-sa-s", a->rate_sa_s, "Controller sample rate [Sa/s] (default 8000)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--amplitude-um", a->amplitude_um, "Amplitude [um] (default 25)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--resolution-um", a->resolution_um,
                  "Encoder resolution [um], 0: exact (default 1.25)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--noise-um", a->noise_um,
                  "Gaussian position noise before rounding, std [um] (default 0)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", a->seed, "Seed of the noise (default 1)");
  cmd->add_option("--phase-deg", a->phase_deg, "Phase of the sine at t = 0 [deg] (default 0)");
  cmd->add_option("--duration-s", a->duration_s, "Length of trace.csv [s] (default: two periods)")
      ->check(CLI::PositiveNumber);
  add_output_options(cmd, a->output, "sampling.json, trace.csv, sampling.png");
  cmd->callback([a] { sample(*a); });
}

void add_fit(CLI::App* parent) {
  auto a = std::make_shared<FitArguments>();
  CLI::App* cmd = parent->add_subcommand(
      "fit", "Four-parameter sine fit of encoder traces (columns time_s, position_um)");
  auto* trace =
      cmd->add_option("trace", a->trace, "Encoder trace CSV with columns time_s, position_um")
          ->check(CLI::ExistingFile);
  cmd->add_option("--batch", a->batch,
                  "Fit every *.csv in this folder (targets from its targets.csv: "
                  "trace,f_target_hz,a_target_um)")
      ->check(CLI::ExistingDirectory)
      ->excludes(trace);
  add_output_options(
      cmd, a->output,
      "fit.json, fit.csv, fit.png (--batch: validation_table.csv, fits.json, validation.png)");
  cmd->callback([a] { fit(*a); });
}

}  // namespace

void add_actuator_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "actuator",
      "Oscillating-roller actuator: force per spring set, reach, controller sampling, sine fits, "
      "a run's roller load");
  cmd->require_subcommand(1);
  add_force(cmd);
  add_reach(cmd);
  add_sample(cmd);
  add_fit(cmd);
  add_actuator_load(cmd);
}

}  // namespace spreadsim::cli
