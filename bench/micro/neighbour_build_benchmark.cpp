// ns per particle of a neighbour-list build on the cohesive pile: binning into cells, the
// half-list search with the skin, and carrying the contact history of touching pairs over.
#include <benchmark/benchmark.h>

#include "pile_state.hpp"

namespace spreadsim::bench {
namespace {

void BM_NeighbourBuild(benchmark::State& state) {
  const dem::Simulation sim = settled_pile();
  dem::ParticleStore particles = sim.particles();
  dem::NeighbourList list = sim.neighbours();
  dem::NeighbourSettings settings = sim.settings().neighbours;
  settings.resort_every_builds = 0;  // the same order every build: the list alone is timed
  for (auto _ : state) {
    list.build(particles, sim.settings().domain, settings);
    benchmark::DoNotOptimize(list.partner.data());
  }
  const double n = static_cast<double>(particles.size());
  state.counters["pairs"] = static_cast<double>(list.pair_count());
  state.counters["ns_per_particle"] = benchmark::Counter(
      n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_NeighbourBuild)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace spreadsim::bench

BENCHMARK_MAIN();
