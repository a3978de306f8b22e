#pragma once
// What the powder's load on a transversely oscillating roller does to its amplitude, read from a
// spreading run's folder: the load along y over the tool's pass over the analysis window, from
// actuator.csv (an actuator-driven run) or thermo.csv (a prescribed one, whose rows must resolve
// the oscillation: output.thermo_every_s at most a quarter period), scaled from the simulated
// width to the roller's length; its component at the oscillation's frequency, F1, and the
// amplitude F1 / |k_T - m w^2 + i b w| by which it can move the actuator model's roller.
#include <filesystem>
#include <string>

namespace spreadsim::process {

struct RollerLoadOptions {
  std::filesystem::path spring_sets_file;  // the design
  std::string spring_set;                  // empty: the run's own, else the set needing least force
  double roller_length_m = 0.0;            // 0: the run's own, else 80 mm
};

struct RollerLoad {
  std::filesystem::path source;  // the series read
  double frequency_hz = 0.0, target_amplitude_m = 0.0;
  double from_s = 0.0, to_s = 0.0;
  std::size_t samples = 0;
  double load_scale = 0.0;               // roller length / simulated width
  double rms_n = 0.0, harmonic_n = 0.0;  // on the whole roller
  std::string spring_set;
  double dynamic_stiffness_n_m = 0.0;
  double amplitude_change_m = 0.0;  // harmonic_n / dynamic_stiffness_n_m
};

RollerLoad roller_load(const std::filesystem::path& run, const RollerLoadOptions& options);

}  // namespace spreadsim::process
