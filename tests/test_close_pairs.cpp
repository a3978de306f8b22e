// The force loop's close pairs (dem/close_pairs.hpp) change which listed pairs it reads at each
// step, and nothing else.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace spreadsim::dem {
namespace {

struct SettledPile {
  ParticleStore particles;
  std::size_t listed_pairs = 0, close_pairs = 0, touching_pairs = 0;
  std::int64_t builds = 0, close_pair_refreshes = 0, refreshes_near_moved = 0;
};

// Two powders whose pairs keep coming into reach from beyond the margin, so that the sets are
// made again many times between rebuilds: a cohesive powder thrown onto a floor, where most
// particles move at once (the sets are made from the whole list), and a still powder crossed by
// a few fast particles, whose sets are made again near the particles that move.
enum class Powder { thrown, mostly_still };

Simulation powder(Powder kind, bool close_pair_sets) {
  constexpr double size = 0.5e-3;
  Material m;
  const bool thrown = kind == Powder::thrown;
  auto settings = test::box_settings(m, size, !thrown, thrown ? Vec3{0, 0, -9.81} : Vec3{});
  settings.close_pair_sets = close_pair_sets;
  if (!thrown) {
    ParticleStore particles = test::random_gas(400, size, 11, 0.0);
    for (std::size_t i = 0; i < particles.size(); i += 25)
      particles.velocity[i] = {0.04, 0.03 - 0.0002 * static_cast<double>(i), 0.01};
    return Simulation(settings, std::move(particles), {});
  }
  settings.domain.periodic = {true, true, false};
  const PlaneWall floor{{0, 0, 0}, {0, 0, 1}, {}, 0.8, 1.0};
  return Simulation(settings, test::random_gas(400, size, 11, 0.3), {floor});
}

constexpr int kSteps = 1500;

SettledPile settle(Powder kind, bool close_pair_sets) {
  Simulation sim = powder(kind, close_pair_sets);
  sim.run(kSteps);
  return {sim.particles(),
          sim.neighbours().pair_count(),
          sim.close_pair_count(),
          sim.touching_pairs(),
          sim.counters().neighbour_builds,
          sim.close_pair_refreshes(),
          sim.close_pair_refreshes_near_moved()};
}

void expect_the_same_run_reading_fewer_pairs(Powder kind) {
  const SettledPile with = settle(kind, true), without = settle(kind, false);
  ASSERT_GT(with.touching_pairs, 0u);
  EXPECT_EQ(with.touching_pairs, without.touching_pairs);
  test::expect_same_particles(with.particles, without.particles);
  // Without sets the loop reads the whole list, made again only at rebuilds.
  EXPECT_EQ(without.close_pairs, without.listed_pairs);
  EXPECT_EQ(without.close_pair_refreshes, without.builds);
  EXPECT_EQ(without.refreshes_near_moved, 0);
  // With them it reads fewer, and the margin, not the rebuilds, decides how often they are made.
  EXPECT_LT(with.close_pairs, with.listed_pairs);
  EXPECT_GT(with.close_pair_refreshes + with.refreshes_near_moved, 2 * with.builds);
  if (kind == Powder::thrown) {
    EXPECT_GT(with.close_pair_refreshes, 2 * with.builds);
  } else {  // most are made near the particles that moved
    EXPECT_GT(with.refreshes_near_moved, 2 * with.close_pair_refreshes);
  }
}

TEST(ClosePairs, ChangeNothingButHowManyPairsTheForceLoopReads) {
  expect_the_same_run_reading_fewer_pairs(Powder::thrown);
}

TEST(ClosePairs, MadeNearTheParticlesThatMovedChangeNothingEither) {
  expect_the_same_run_reading_fewer_pairs(Powder::mostly_still);
}

// At every step, every listed pair within the force loop's reach bound (R_i + R_j)(1 + c/4) + g
// is in the set: the set may hold more, never less.
void expect_every_pair_within_reach_in_the_set(Powder kind) {
  Simulation sim = powder(kind, true);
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
  // About 40 pairs within reach per step in the thrown powder, 9 in the still one.
  EXPECT_GT(checked, (kind == Powder::thrown ? 20u : 5u) * kSteps);
  if (kind == Powder::mostly_still) {
    EXPECT_GT(sim.close_pair_refreshes_near_moved(), 10);
  }
}

TEST(ClosePairs, HoldEveryPairWithinReachAtEveryStep) {
  expect_every_pair_within_reach_in_the_set(Powder::thrown);
}

TEST(ClosePairs, MadeNearTheParticlesThatMovedHoldEveryPairWithinReach) {
  expect_every_pair_within_reach_in_the_set(Powder::mostly_still);
}

// The pairs of each particle as partner, ascending: with its own row, every pair it is in.
TEST(PartnerIndex, ListsEachParticlesPairsAsPartnerInOrder) {
  const std::vector<std::uint32_t> partner{2, 1, 2, 0, 2, 1};
  PartnerIndex index;
  EXPECT_FALSE(index.built());
  index.build(partner, 4);
  ASSERT_TRUE(index.built());
  const auto as_vector = [&](std::uint32_t i) {
    const auto pairs = index.pairs_of(i);
    return std::vector<std::uint32_t>(pairs.begin(), pairs.end());
  };
  EXPECT_EQ(as_vector(0), (std::vector<std::uint32_t>{3}));
  EXPECT_EQ(as_vector(1), (std::vector<std::uint32_t>{1, 5}));
  EXPECT_EQ(as_vector(2), (std::vector<std::uint32_t>{0, 2, 4}));
  EXPECT_TRUE(as_vector(3).empty());
}

}  // namespace
}  // namespace spreadsim::dem
