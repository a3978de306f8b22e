#include <omp.h>

#include <iostream>

#include "commands.hpp"
#include "core/config.hpp"
#include "process/explicit_scenario.hpp"
#include "process/run_scenario.hpp"
#include "spreadsim/build_info.hpp"

namespace spreadsim::cli {

void use_threads(int threads) {
  if (threads > 0) omp_set_num_threads(threads);
}

namespace {
struct RunArguments {
  std::string scenario;
  std::string out;
  int threads = 0;
  bool quiet = false;
  std::vector<std::string> overrides;
};

std::string default_scenario() {
  return std::string(build_info::source_dir) + "/scenarios/drop_demo/drop_demo.toml";
}

void run(const RunArguments& args) {
  use_threads(args.threads);
  const std::string file = args.scenario.empty() ? default_scenario() : args.scenario;
  ConfigDocument document = ConfigDocument::from_file(file);
  for (const auto& assignment : args.overrides) document.apply_override(assignment);
  const process::ExplicitScenario scenario = process::read_explicit_scenario(document);
  const std::filesystem::path out = args.out.empty() ? "runs/" + scenario.name : args.out;
  if (!args.quiet)
    std::cerr << "spreadsim run: " << file << " (" << scenario.particles.size() << " particles, "
              << omp_get_max_threads() << " threads) -> " << out.string() << "\n";
  const auto metrics = process::run_explicit_scenario(
      scenario, {out, args.quiet ? nullptr : &std::cerr});
  std::cout << "run folder: " << out.string() << "\n"
            << "steps: " << metrics["steps"] << ", wall time: " << metrics["wall_time_s"]
            << " s, particle-steps/s: " << metrics["particle_steps_per_s"] << "\n"
            << "kinetic_energy_j: " << metrics["kinetic_energy_j"] << "\n";
}
}  // namespace

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Run a scenario (default: the shipped demo scenarios/drop_demo/drop_demo.toml)");
  cmd->add_option("scenario", args->scenario, "Scenario TOML file");
  cmd->add_option("--out", args->out, "Run folder to write (default: runs/<scenario name>)");
  cmd->add_option("--threads", args->threads, "OpenMP threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--set", args->overrides,
                  "Override a scenario key, e.g. --set material.restitution=0.6 (repeatable)");
  cmd->add_flag("--quiet", args->quiet, "No progress lines on stderr");
  cmd->callback([args] { run(*args); });
}

}  // namespace spreadsim::cli
