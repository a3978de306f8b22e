// ns per contact of the contact law (normal spring-dashpot, Coulomb tangential spring with
// history, rolling spring, DMT adhesion) on the touching pairs of the cohesive pile, evaluated
// from an array of contact geometries and motions (the law alone, no neighbour list, no scatter):
// one contact at a time (as walls use it), and in batches, one contact per SIMD lane (as pairs do).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/pair_batch.hpp"
#include "pile_state.hpp"

namespace spreadsim::bench {
namespace {

using Law = dem::SpringDashpotLaw<dem::CoulombRolling, dem::DmtAdhesion>;

struct PairSample {
  std::vector<dem::PairBatch::Input> input;  // the same pairs, as the batch takes them
  std::vector<dem::ContactGeometry> geometry;
  std::vector<dem::ContactMotion> motion;
  std::vector<dem::ContactHistory> history;
  dem::ContactParameters params;
  double dt = 0.0;
};

// The pairs of the pile's list within the law's reach (touching or in adhesion range).
PairSample pile_pairs() {
  const dem::Simulation sim = settled_pile();
  const auto& p = sim.particles();
  const auto& nl = sim.neighbours();
  PairSample s;
  s.params = dem::derive_contact_parameters(sim.settings().material);
  s.dt = sim.time_step();
  for (std::uint32_t i = 0; i + 1 < nl.row_start.size(); ++i)
    for (std::uint32_t k = nl.row_start[i]; k < nl.row_start[i + 1]; ++k) {
      const std::uint32_t j = nl.partner[k];
      const Vec3 d = nl.offset(k, p.position);
      const double distance = norm(d), radius_sum = p.radius[i] + p.radius[j];
      const double gap = distance - radius_sum,
                   r_star = dem::effective_radius(p.radius[i], p.radius[j]);
      if (gap > Law::reach(r_star, s.params)) continue;
      s.geometry.push_back({(1.0 / distance) * d, gap, r_star,
                            dem::root_effective_mass(p.mass[i], p.mass[j]), p.radius[i] + 0.5 * gap,
                            p.radius[j] + 0.5 * gap});
      s.motion.push_back(
          {p.velocity[i], p.velocity[j], p.angular_velocity[i], p.angular_velocity[j]});
      s.history.push_back(nl.history[k]);
      s.input.push_back({d, p.radius[i], p.radius[j], r_star,
                         dem::root_effective_mass(p.mass[i], p.mass[j]), s.motion.back(),
                         nl.history[k]});
    }
  return s;
}

void BM_ContactLaw(benchmark::State& state) {
  PairSample s = pile_pairs();
  const std::size_t n = s.geometry.size();
  std::size_t overlapping = 0;
  for (const auto& g : s.geometry) overlapping += g.gap < 0.0;
  Vec3 sum{};
  for (auto _ : state) {
    for (std::size_t k = 0; k < n; ++k)
      sum += Law::evaluate(s.geometry[k], s.motion[k], s.history[k], s.params, s.dt).force_i;
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
  state.counters["contacts"] = static_cast<double>(n);
  state.counters["overlapping"] = static_cast<double>(overlapping);
  state.counters["ns_per_contact"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
}
BENCHMARK(BM_ContactLaw)->Unit(benchmark::kMillisecond);

// The same pairs through PairBatch: filling each batch of 64 and the vectorised law, no scatter.
void BM_ContactLawBatch(benchmark::State& state) {
  const PairSample s = pile_pairs();
  const std::size_t n = s.input.size();
  dem::PairBatch batch;
  Vec3 sum{};
  for (auto _ : state) {
    for (std::size_t first = 0; first < n; first += dem::PairBatch::capacity) {
      const std::size_t last = std::min(n, first + dem::PairBatch::capacity);
      for (std::size_t k = first; k < last; ++k)
        batch.add({static_cast<std::uint32_t>(k), 0, 1}, s.input[k]);
      batch.evaluate<Law>(s.params, s.dt);
      sum += batch.result(0).force_i;
      batch.clear();
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
  state.counters["ns_per_contact"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
}
BENCHMARK(BM_ContactLawBatch)->Unit(benchmark::kMillisecond);

// One whole step of the pile (forces over the half list, floor, integration; a rebuild when due),
// per particle: the figure the throughput benchmark reports, at one thread.
void BM_PileStep(benchmark::State& state) {
  dem::Simulation sim = settled_pile();
  for (auto _ : state) sim.step();
  const double n = static_cast<double>(sim.particles().size());
  state.counters["pairs"] = static_cast<double>(sim.neighbours().pair_count());
  state.counters["ns_per_particle_step"] = benchmark::Counter(
      n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PileStep)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace spreadsim::bench
