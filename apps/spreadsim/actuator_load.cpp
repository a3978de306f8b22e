// `spreadsim actuator load RUN`: the powder's load on a run's oscillating roller, and the
// amplitude it can take off the actuator model's roller (process/roller_load.hpp).
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "process/roller_load.hpp"

namespace spreadsim::cli {

namespace {

struct LoadArguments {
  std::string run;
  std::string spring_sets;
  std::string spring_set;
  double roller_length_mm = 0.0;
};

void load(const LoadArguments& a) {
  const process::RollerLoad r =
      process::roller_load(a.run, {a.spring_sets, a.spring_set, a.roller_length_mm * 1e-3});
  std::printf(
      "load: %s, %zu samples from %.6g to %.6g s (the tool's pass over the window), "
      "times %.6g (roller length / simulated width)\n",
      r.source.c_str(), r.samples, r.from_s, r.to_s, r.load_scale);
  std::printf("powder load on the roller along y: rms %.4g N, at %.6g Hz %.4g N\n", r.rms_n,
              r.frequency_hz, r.harmonic_n);
  std::printf("spring set %s: dynamic stiffness %.4g N/m at %.6g Hz\n", r.spring_set.c_str(),
              r.dynamic_stiffness_n_m, r.frequency_hz);
  std::printf("amplitude the load can move the roller by: %.4g um (target %.4g um: %.3g %%)\n",
              r.amplitude_change_m * 1e6, r.target_amplitude_m * 1e6,
              100.0 * r.amplitude_change_m / r.target_amplitude_m);
}

}  // namespace

void add_actuator_load(CLI::App* parent) {
  auto a = std::make_shared<LoadArguments>();
  CLI::App* cmd = parent->add_subcommand(
      "load",
      "The powder's load on a spreading run's oscillating roller (actuator.csv or thermo.csv) and "
      "the amplitude it can take off the model's roller");
  cmd->add_option("run", a->run, "Run folder (finished or paused) of a transverse oscillation")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--spring-sets", a->spring_sets,
                  "Spring-set TOML file (default: the run's, else "
                  "scenarios/actuator/spring_sets.toml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--spring-set", a->spring_set,
                  "Set name (default: the run's, else the set needing least force)");
  cmd->add_option("--roller-length-mm", a->roller_length_mm,
                  "The real roller's length (default: the run's, else 80)")
      ->check(CLI::PositiveNumber);
  cmd->callback([a] { load(*a); });
}

}  // namespace spreadsim::cli
