#include <omp.h>

#include <cstdlib>
#include <iostream>

#include "commands.hpp"
#include "core/config.hpp"
#include "core/data_dir.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/idle_cores.hpp"
#include "io/run_folder.hpp"
#include "process/run_document.hpp"
#include "process/scenario_check.hpp"
#include "process/spreading_scenario.hpp"

namespace spreadsim::cli {

void use_threads(int threads) {
  if (threads > 0) return omp_set_num_threads(threads);
  if (std::getenv("OMP_NUM_THREADS") == nullptr) omp_set_num_threads(idle_cores());
}

namespace {
struct RunArguments {
  std::string scenario;
  std::string out;
  int threads = 0;
  bool quiet = false;
  bool overwrite = false;
  std::vector<std::string> overrides;
  std::vector<std::string> unset;
  std::string restart;
  double pause_at_s = 0.0;
  std::string from_preparation;
  bool preparation_only = false;  // `spreadsim prepare`
  bool check = false;
};

std::string default_scenario() {
  return (data_dir() / "scenarios/spreading_demo/spreading_demo.toml").string();
}

std::ostream* progress_stream(const RunArguments& args) {
  return args.quiet ? nullptr : &std::cerr;
}

void report(const process::SpreadingOutcome& outcome) {
  if (!outcome.finished) {
    std::cout << "paused; work folder: " << outcome.folder.string() << "\n";
    return;
  }
  const auto& m = outcome.metrics;
  if (outcome.preparation) {
    std::cout << "prepared: " << outcome.folder.string() << "\n"
              << "t = " << m["time_s"] << " s after " << m["steps"]
              << " steps, wall time: " << m["wall_time_s"]
              << " s\nspread from it with: spreadsim run SCENARIO --from-preparation "
              << outcome.folder.string() << "\n";
    return;
  }
  std::cout << "run folder: " << outcome.folder.string() << "\n"
            << "steps: " << m["steps"] << ", wall time: " << m["wall_time_s"]
            << " s, particle-steps/s: " << m["particle_steps_per_s"] << "\n";
  for (const char* key : {"packing_fraction_mean", "packing_fraction_std", "mean_layer_height_um",
                          "coverage", "particles_removed"})
    std::cout << key << ": " << m[key] << "\n";
}

void report_explicit(const process::SpreadingOutcome& outcome) {
  const auto& m = outcome.metrics;
  std::cout << "run folder: " << outcome.folder.string() << "\n"
            << "steps: " << m["steps"] << ", wall time: " << m["wall_time_s"]
            << " s, particle-steps/s: " << m["particle_steps_per_s"] << "\n"
            << "kinetic_energy_j: " << m["kinetic_energy_j"] << "\n";
}

void print_check(const process::ScenarioCheck& check) {
  std::cout << check.name << ": " << check.kind << " run of " << check.particles << " particles, "
            << format_number(check.simulated_s) << " s simulated in " << check.steps
            << " steps; nothing was run\n";
}

// A work folder copied or renamed without its `.partial` is taken for the finished run's name,
// whose work folder is then missing: say what to call it instead.
void refuse_a_work_folder_renamed(const std::filesystem::path& given,
                                  const std::filesystem::path& out) {
  namespace fs = std::filesystem;
  const fs::path work = out.string() + ".partial";
  if (fs::is_directory(work) || !fs::is_regular_file(given / "checkpoint.bin") ||
      !fs::is_regular_file(given / "scenario.toml"))
    return;
  throw Error(given.string() +
              " holds an unfinished run, but a run's work folder is named after the run with "
              ".partial: rename it to " +
              work.string() + " and continue with --restart " + work.string() +
              " (the finished run then goes to " + out.string() + ")");
}

void restart(const RunArguments& args) {
  if (!args.scenario.empty() || !args.overrides.empty() || !args.unset.empty())
    throw Error(
        "--restart continues the run exactly as it was started: give no scenario, --set or "
        "--unset");
  const std::filesystem::path out = io::RunFolder::destination_of_partial(args.restart);
  if (!args.out.empty() && std::filesystem::absolute(args.out).lexically_normal() !=
                               std::filesystem::absolute(out).lexically_normal())
    throw Error("--restart " + args.restart + " finishes into " + out.string() +
                ", its folder when it was started; --out " + args.out +
                " names another (move the finished folder afterwards)");
  refuse_a_work_folder_renamed(args.restart, out);
  process::SpreadingRunOptions options;
  options.out_dir = out;
  options.progress = progress_stream(args);
  options.restart = true;
  if (args.pause_at_s > 0.0) options.pause_at_s = args.pause_at_s;
  const auto scenario = process::scenario_of_work_folder(out.string() + ".partial");
  if (!args.quiet) process::say_start(std::cerr, scenario, out);
  report(process::run_spreading(scenario, options));
}

void run(const RunArguments& args) {
  use_threads(args.threads);
  if (!args.restart.empty()) {
    if (!args.from_preparation.empty())
      throw Error("--restart and --from-preparation exclude each other");
    if (args.check)
      throw Error(
          "--check reads a scenario before a run; a restart continues one as it was checked");
    return restart(args);
  }
  const std::string file = args.scenario.empty() ? default_scenario() : args.scenario;
  ConfigDocument document = ConfigDocument::from_file(file);
  for (const auto& key : args.unset) document.remove_key(key);
  for (const auto& assignment : args.overrides) document.apply_override(assignment);
  if (args.check) return print_check(process::check_scenario(document));
  process::DocumentRunOptions options;
  options.out = args.out;
  options.progress = progress_stream(args);
  options.overwrite = args.overwrite;
  if (args.pause_at_s > 0.0) options.pause_at_s = args.pause_at_s;
  options.preparation_only = args.preparation_only;
  if (!args.from_preparation.empty()) options.from_preparation = args.from_preparation;
  const auto outcome = process::run_document(document, options);
  if (outcome.explicit_particles)
    report_explicit(outcome);
  else
    report(outcome);
}

// The options `run` and `prepare` share.
void add_common_options(CLI::App* cmd, RunArguments& args) {
  cmd->add_option("scenario", args.scenario, "Scenario TOML file");
  cmd->add_option("--threads", args.threads,
                  "OpenMP threads (default: OMP_NUM_THREADS, else the cores idle at the start)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--set", args.overrides,
                  "Override a scenario key, e.g. --set material.restitution=0.6 (repeatable)");
  cmd->add_option(
      "--unset", args.unset,
      "Remove a scenario key so that its default applies, before any --set, e.g. --unset "
      "kinematics.frequency_hz --set kinematics.rpm=250 (repeatable)");
  cmd->add_flag("--quiet", args.quiet, "No progress lines on stderr");
  cmd->add_option("--restart", args.restart,
                  "Continue an unfinished spreading run or preparation from the checkpoint in DIR "
                  "(its .partial folder)");
  cmd->add_option("--pause-at-s", args.pause_at_s,
                  "Spreading runs: write a checkpoint at this simulated time [s] and stop "
                  "(continue with --restart)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--check", args.check,
                "Read and resolve the scenario as the run would (particles, tool, steps, frames, "
                "memory), print "
                "what it would run and stop; an error is the one the run would stop at");
  cmd->add_flag(
      "--overwrite", args.overwrite,
      "Replace the output folder if it exists (an unfinished run's checkpoint is never replaced)");
}
}  // namespace

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run a scenario: a spreading process or explicit particles (default: the spreading demo, " +
          default_scenario() + ")");
  add_common_options(cmd, *args);
  cmd->add_option("--out", args->out, "Run folder to write (default: runs/<scenario name>)");
  cmd->add_option(
      "--from-preparation", args->from_preparation,
      "Spreading runs: start the spread stage from the prepared powder in DIR (made by `spreadsim "
      "prepare` from a scenario that differs at most in kinematics, traverse velocity, tool stop, "
      "relax, "
      "analysis and output)");
  cmd->callback([args] { run(*args); });

  auto prepare_args = std::make_shared<RunArguments>();
  prepare_args->preparation_only = true;
  CLI::App* prepare = app.add_subcommand(
      "prepare",
      "Fill, settle and lift a spreading scenario's powder once, for runs that start from it "
      "(spreadsim run --from-preparation DIR)");
  add_common_options(prepare, *prepare_args);
  prepare->add_option("--out", prepare_args->out,
                      "Preparation folder to write (default: runs/<scenario name>-preparation)");
  prepare->callback([prepare_args] { run(*prepare_args); });
}

}  // namespace spreadsim::cli
