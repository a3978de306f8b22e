// The list build's first test of a cell's candidates (dem/candidate_filter.hpp) passes every
// candidate within the reach bound plus the skin, and only a few beyond it.
#include <gtest/gtest.h>

#include <random>

#include "dem/candidate_filter.hpp"

namespace spreadsim::dem {
namespace {

// 203 candidates (25 lanes of eight and a partial one) of radius 10-30 um scattered about a
// particle, many just inside and just outside its reach.
struct Cell {
  ParticleStore particles;
  std::vector<std::uint32_t> members;
};

Cell scattered_cell() {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Cell cell;
  for (int k = 0; k < 203; ++k) {
    const Vec3 x{120e-6 * unit(rng), 120e-6 * unit(rng), 120e-6 * unit(rng)};
    cell.particles.add(k + 1, x, 10e-6 + 20e-6 * unit(rng), 4430.0, {});
    cell.members.push_back(static_cast<std::uint32_t>(202 - k));  // cell order differs
  }
  return cell;
}

TEST(CandidateFilter, PassesEveryCandidateWithinReachAndLittleElse) {
  const Cell cell = scattered_cell();
  CellOrdered ordered;
  ordered.fill(cell.members, cell.particles);
  NeighbourSettings settings;
  settings.skin = 8e-6;
  settings.cutoff_relative = 0.01;
  settings.cutoff_absolute = 1e-6;
  const ReachBound bound(settings);
  const Vec3 centre{60e-6, 60e-6, 60e-6}, shift{0.0, 0.0, -2e-5};
  const double radius = 15e-6;
  const CandidateTest test{centre - shift, radius, bound, settings.skin};
  std::vector<std::uint32_t> hits(203), one_by_one(203);
  for (const auto& [begin, end] : {std::pair{0u, 203u}, std::pair{5u, 12u}, std::pair{7u, 7u}}) {
    const std::uint32_t found = near_candidates(ordered, begin, end, test, hits.data());
    const std::uint32_t scalar =
        near_candidates_one_by_one(ordered, begin, end, test, one_by_one.data());
    ASSERT_EQ(found, scalar);
    for (std::uint32_t h = 0; h < found; ++h) ASSERT_EQ(hits[h], one_by_one[h]);
    std::size_t within = 0, h = 0;
    for (std::uint32_t k = begin; k < end; ++k) {
      const std::uint32_t j = cell.members[k];
      const double reach = bound(radius, cell.particles.radius[j]) + settings.skin;
      const double distance = norm(cell.particles.position[j] + shift - centre);
      const bool passed = h < found && hits[h] == k;
      h += passed;
      if (distance < reach) {
        ++within;
        EXPECT_TRUE(passed) << "candidate " << k << " within reach was turned away";
      } else if (distance > (1.0 + 1e-6) * reach) {
        EXPECT_FALSE(passed) << "candidate " << k << " beyond reach passed";
      }
    }
    EXPECT_EQ(h, found);  // the hits come in cell order
    if (end - begin > 100) {
      EXPECT_GT(within, 10u);
    }
  }
}

}  // namespace
}  // namespace spreadsim::dem
