// The force loop's close pairs (dem/close_pairs.hpp) change which listed pairs it reads at each
// step, and nothing else.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace spreadsim::dem {
namespace {

struct SettledPile {
  ParticleStore particles;
  std::size_t listed_pairs = 0, close_pairs = 0, touching_pairs = 0;
  std::int64_t builds = 0, close_pair_refreshes = 0;
};

// A cohesive powder thrown onto a floor, so that pairs keep coming into reach from beyond the
// margin: the set is made again many times between rebuilds.
Simulation thrown_powder(bool close_pair_sets) {
  constexpr double size = 0.5e-3;
  Material m;
  auto settings = test::box_settings(m, size, false, {0, 0, -9.81});
  settings.domain.periodic = {true, true, false};
  settings.close_pair_sets = close_pair_sets;
  const PlaneWall floor{{0, 0, 0}, {0, 0, 1}, {}, 0.8, 1.0};
  return Simulation(settings, test::random_gas(400, size, 11, 0.3), {floor});
}

constexpr int kSteps = 1500;

SettledPile settle(bool close_pair_sets) {
  Simulation sim = thrown_powder(close_pair_sets);
  sim.run(kSteps);
  return {sim.particles(),      sim.neighbours().pair_count(),   sim.close_pair_count(),
          sim.touching_pairs(), sim.counters().neighbour_builds, sim.close_pair_refreshes()};
}

TEST(ClosePairs, ChangeNothingButHowManyPairsTheForceLoopReads) {
  const SettledPile with = settle(true), without = settle(false);
  ASSERT_GT(with.touching_pairs, 0u);
  EXPECT_EQ(with.touching_pairs, without.touching_pairs);
  test::expect_same_particles(with.particles, without.particles);
  // Without sets the loop reads the whole list, made again only at rebuilds.
  EXPECT_EQ(without.close_pairs, without.listed_pairs);
  EXPECT_EQ(without.close_pair_refreshes, without.builds);
  // With them it reads fewer, and the margin, not the rebuilds, decides when they are made.
  EXPECT_LT(with.close_pairs, with.listed_pairs);
  EXPECT_GT(with.close_pair_refreshes, 2 * with.builds);
}

// At every step, every listed pair within the force loop's reach bound (R_i + R_j)(1 + c/4) + g
// is in the set: the set may hold more, never less.
TEST(ClosePairs, HoldEveryPairWithinReachAtEveryStep) {
  Simulation sim = thrown_powder(true);
  const auto& nl = sim.neighbours();
  const auto& reach = sim.settings().neighbours;
  std::size_t checked = 0;
  for (int s = 0; s < kSteps; ++s) {
    sim.step();
    std::vector<std::uint8_t> in_set(nl.pair_count(), 0);
    for (const auto& range : sim.close_pairs().per_range)
      for (const ClosePair& pair : range) {
        // The entry's copy of the pair must be the list's pair as it is now.
        ASSERT_EQ(pair.i, nl.owner[pair.index]) << "step " << s;
        ASSERT_EQ(pair.j, nl.partner[pair.index]) << "step " << s;
        ASSERT_EQ(pair.image, nl.image[pair.index]) << "step " << s;
        in_set[pair.index] = 1;
      }
    const auto& p = sim.particles();
    for (std::size_t k = 0; k < nl.pair_count(); ++k) {
      const double bound =
          (p.radius[nl.owner[k]] + p.radius[nl.partner[k]]) * (1.0 + 0.25 * reach.cutoff_relative) +
          reach.cutoff_absolute;
      if (norm(nl.offset(k, p.position)) >= bound) continue;
      ++checked;
      ASSERT_TRUE(in_set[k]) << "pair " << k << " within reach but not in the set at step " << s;
    }
  }
  EXPECT_GT(checked, 20u * kSteps);  // about 40 pairs within reach per step
}

}  // namespace
}  // namespace spreadsim::dem
