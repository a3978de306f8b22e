#include <chrono>
#include <cstdio>
#include <omp.h>

#include "commands.hpp"
#include "process/benchmark_workload.hpp"

namespace spreadsim::cli {
namespace {
struct BenchArguments {
  std::string workload;
  std::string particles;
  long steps = 20000;
  long warmup = 100;
  int threads = 0;
};

void bench(const BenchArguments& args) {
  use_threads(args.threads);
  const auto file = args.particles.empty() ? process::default_workload_particles(args.workload)
                                           : std::filesystem::path(args.particles);
  auto w = process::load_benchmark_workload(args.workload, file);
  dem::Simulation sim(w.settings, std::move(w.particles), w.walls);
  sim.run(args.warmup);  // untimed, as the peers' inputs do
  const auto builds_before = sim.counters().neighbour_builds;
  const auto start = std::chrono::steady_clock::now();
  sim.run(args.steps);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double n = static_cast<double>(sim.particles().size());
  std::printf("workload: %s (%s)\n", args.workload.c_str(), file.c_str());
  std::printf("threads: %d\n", omp_get_max_threads());
  std::printf("timed_steps: %ld\n", args.steps);
  std::printf("neighbour_builds: %lld\n", static_cast<long long>(sim.counters().neighbour_builds - builds_before));
  std::printf("neighbour_pairs: %zu\n", sim.neighbours().pair_count());
  std::printf("touching_pairs: %zu\n", sim.touching_pairs());
  std::printf("wall_time_s: %.3f\n", seconds);
  std::printf("kinetic_energy_j: %.6e\n", sim.particles().kinetic_energy());
  std::printf("rotational_energy_j: %.6e\n", sim.particles().rotational_energy());
  std::printf("particles: %zu\n", sim.particles().size());
  std::printf("particle_steps_per_s: %.4g\n", n * static_cast<double>(args.steps) / seconds);
}
}  // namespace

void add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArguments>();
  CLI::App* cmd = app.add_subcommand("bench", "Throughput benchmark on a shared workload");
  cmd->add_option("workload", args->workload, "cohesive-pack or cohesive-pile")
      ->required()
      ->check(CLI::IsMember(process::benchmark_workload_names()));
  cmd->add_option("--particles", args->particles,
                  "Initial state (default: shared/bench/<workload>/particles.txt)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--steps", args->steps, "Timed steps (default 20000)")->check(CLI::PositiveNumber);
  cmd->add_option("--warmup", args->warmup, "Untimed steps before timing (default 100)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--threads", args->threads, "OpenMP threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([args] { bench(*args); });
}

}  // namespace spreadsim::cli
