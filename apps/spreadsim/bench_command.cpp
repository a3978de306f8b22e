#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "core/error.hpp"
#include "process/benchmark_workload.hpp"
#include "process/spread_benchmark.hpp"

namespace spreadsim::cli {
namespace {
struct BenchArguments {
  std::string workload;
  std::string particles;
  std::string prepare;
  long steps = 0;  // 0: the workload's default
  long warmup = 100;
  int threads = 0;
  bool quiet = false;
};

bool is_spread_workload(const std::string& name) {
  const auto& names = process::spread_benchmark_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::vector<std::string> workload_names() {
  std::vector<std::string> names = process::benchmark_workload_names();
  for (const auto& name : process::spread_benchmark_names()) names.push_back(name);
  return names;
}

// Per body: the particles its candidate lists hold and those touching it, after the last step.
void print_boundary_contacts(const dem::Simulation& sim) {
  const dem::World& world = sim.world();
  for (std::size_t m = 0; m < world.meshes.size(); ++m) {
    const std::size_t boundary = world.walls.size() + m;
    std::printf("body_%s: %zu candidates, %zu touching\n", world.meshes[m].name.c_str(),
                sim.candidate_count(boundary), world.touching(boundary));
  }
}

// Times `steps` after `warmup` untimed ones (as the peers' inputs do) and prints the figures.
void time_and_report(dem::Simulation& sim, const BenchArguments& args, long steps,
                     const std::string& source) {
  sim.run(args.warmup);
  const auto builds_before = sim.counters().neighbour_builds;
  const auto refreshes_before = sim.close_pair_refreshes();
  const auto local_refreshes_before = sim.close_pair_refreshes_near_moved();
  const double rebuild_seconds_before = sim.rebuild_seconds();
  const auto removed_before = sim.counters().particles_removed;
  const double n = static_cast<double>(sim.particles().size());
  const double t0 = sim.time();
  const auto start = std::chrono::steady_clock::now();
  sim.run(steps);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("workload: %s (%s)\n", args.workload.c_str(), source.c_str());
  std::printf("threads: %d\n", omp_get_max_threads());
  std::printf("simulated_time_s: %.6g to %.6g\n", t0, sim.time());
  std::printf("particles_removed: %lld\n",
              static_cast<long long>(sim.counters().particles_removed - removed_before));
  std::printf("timed_steps: %ld\n", steps);
  const auto builds = sim.counters().neighbour_builds - builds_before;
  const double rebuild_seconds = sim.rebuild_seconds() - rebuild_seconds_before;
  std::printf("neighbour_builds: %lld\n", static_cast<long long>(builds));
  std::printf("neighbour_build_wall_s: %.3f (%.2f ms a build)\n", rebuild_seconds,
              builds > 0 ? 1e3 * rebuild_seconds / static_cast<double>(builds) : 0.0);
  std::printf("close_pair_refreshes: %lld\n",
              static_cast<long long>(sim.close_pair_refreshes() - refreshes_before));
  std::printf(
      "close_pair_refreshes_near_moved: %lld\n",
      static_cast<long long>(sim.close_pair_refreshes_near_moved() - local_refreshes_before));
  std::printf("neighbour_pairs: %zu\n", sim.neighbours().pair_count());
  std::printf("close_pairs: %zu\n", sim.close_pair_count());
  std::printf("touching_pairs: %zu\n", sim.touching_pairs());
  print_boundary_contacts(sim);
  std::printf("wall_time_s: %.3f\n", seconds);
  std::printf("kinetic_energy_j: %.6e\n", sim.particles().kinetic_energy());
  std::printf("rotational_energy_j: %.6e\n", sim.particles().rotational_energy());
  std::printf("particles: %zu\n", sim.particles().size());
  std::printf("particle_steps_per_s: %.4g\n", n * static_cast<double>(steps) / seconds);
}

void bench(const BenchArguments& args) {
  use_threads(args.threads);
  if (is_spread_workload(args.workload)) {
    if (!args.particles.empty())
      throw Error(
          "--particles is for the static workloads; a spread workload starts from --prepare DIR");
    const std::filesystem::path folder =
        args.prepare.empty() ? "runs/bench/" + args.workload : args.prepare;
    auto bench =
        process::load_spread_benchmark(args.workload, folder, args.quiet ? nullptr : &std::cerr);
    const long steps =
        args.steps > 0 ? args.steps : (args.workload == "paper-spread" ? 2000 : 20000);
    time_and_report(*bench.simulation, args, steps, (folder / "at_heap.bin").string());
    return;
  }
  if (!args.prepare.empty()) throw Error("--prepare is for the spread workloads");
  const auto file = args.particles.empty() ? process::default_workload_particles(args.workload)
                                           : std::filesystem::path(args.particles);
  auto w = process::load_benchmark_workload(args.workload, file);
  dem::Simulation sim(w.settings, std::move(w.particles), w.walls);
  time_and_report(sim, args, args.steps > 0 ? args.steps : 20000, file.string());
}
}  // namespace

void add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArguments>();
  CLI::App* cmd =
      app.add_subcommand("bench", "Throughput benchmark on a shared workload or the spreading job");
  cmd->add_option("workload", args->workload,
                  "cohesive-pack or cohesive-pile (static, shared/bench/), paper-spread or "
                  "demo-spread (the spread "
                  "stage of the reference study's case or of the default job, from the tool's "
                  "first contact)")
      ->required()
      ->check(CLI::IsMember(workload_names()));
  cmd->add_option("--particles", args->particles,
                  "Initial state (default: shared/bench/<workload>/particles.txt)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--prepare", args->prepare,
                  "Spread workloads: folder of the starting state, made there once (preparation "
                  "and the approach "
                  "to the heap; default runs/bench/<workload>) and reused")
      ->check(CLI::NonexistentPath | CLI::ExistingDirectory);
  cmd->add_option("--steps", args->steps, "Timed steps (default 20000; paper-spread 2000)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--quiet", args->quiet, "No progress lines while the starting state is made");
  cmd->add_option("--warmup", args->warmup, "Untimed steps before timing (default 100)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--threads", args->threads,
                  "OpenMP threads (default: OMP_NUM_THREADS, else the cores idle at the start)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([args] { bench(*args); });
}

}  // namespace spreadsim::cli
