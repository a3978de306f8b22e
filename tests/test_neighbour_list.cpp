// The half list holds every pair within reach plus skin exactly once, also across periodic faces.
#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "core/binary_archive.hpp"
#include "core/error.hpp"
#include "test_support.hpp"

namespace spreadsim::dem {
namespace {

Vec3 minimum_image(Vec3 d, const Domain& box) {
  for (int a = 0; a < 3; ++a)
    if (box.periodic[a]) d[a] -= box.length(a) * std::round(d[a] / box.length(a));
  return d;
}

// A gas in a cube of edge `size`, laid `copies` times side by side along `axis` (no axis: the
// cube alone), in a box as long.
struct GasInBox {
  ParticleStore particles;
  Domain box;
};
GasInBox gas_along(int count, double size, int axis, int copies, std::array<bool, 3> periodic) {
  const ParticleStore cube = test::random_gas(count, size, 9, 0.0, 0.0);
  GasInBox gas{{}, {{0, 0, 0}, {size, size, size}, periodic}};
  if (axis < 0) copies = 1;
  for (int copy = 0; copy < copies; ++copy)
    for (std::size_t i = 0; i < cube.size(); ++i) {
      Vec3 x = cube.position[i];
      if (axis >= 0) x[axis] += copy * size;
      gas.particles.add(static_cast<std::int64_t>(gas.particles.size()) + 1, x, cube.radius[i],
                        4430.0, {});
    }
  if (axis >= 0) gas.box.max[axis] *= copies;
  return gas;
}

// The list holds each pair within reach plus skin once, through the nearest periodic image, and
// no other; returns how many it holds.
std::size_t expect_brute_force_list(ParticleStore& p, const Domain& box,
                                    const NeighbourSettings& s) {
  NeighbourList list;
  list.build(p, box, s);
  std::set<std::pair<std::int64_t, std::int64_t>> listed;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t k = list.row_start[i]; k < list.row_start[i + 1]; ++k) {
      const std::uint32_t j = list.partner[k];
      const auto key = std::minmax(p.id[i], p.id[j]);
      EXPECT_TRUE(listed.insert(key).second) << "pair listed twice";
      const Vec3 d = p.position[j] + list.image_shift(list.image[k]) - p.position[i];
      EXPECT_NEAR(norm(d), norm(minimum_image(p.position[j] - p.position[i], box)), 1e-15);
    }
  std::size_t expected = 0;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t j = i + 1; j < p.size(); ++j) {
      const double ri = p.radius[i], rj = p.radius[j];
      const double reach = ri + rj + s.cutoff_relative * ri * rj / (ri + rj) + s.skin;
      if (norm(minimum_image(p.position[j] - p.position[i], box)) < reach) {
        ++expected;
        EXPECT_TRUE(listed.count(std::minmax(p.id[i], p.id[j]))) << "missing pair";
      }
    }
  EXPECT_EQ(listed.size(), expected);
  return expected;
}

// The cell index lays the axis the particles span most slowest: each stretched axis in turn, so
// that every order of the axes is tried.
TEST(NeighbourList, MatchesBruteForceIncludingPeriodicImages) {
  for (const int long_axis : {-1, 0, 1, 2})
    for (bool periodic : {false, true}) {
      SCOPED_TRACE("long axis " + std::to_string(long_axis) + (periodic ? ", periodic" : ""));
      const double size = 0.3e-3;
      auto [p, box] = gas_along(250, size, long_axis, 3, {periodic, periodic, false});
      NeighbourSettings s;
      s.skin = 4e-6;
      s.cutoff_relative = 0.01;
      EXPECT_GT(expect_brute_force_list(p, box, s), 30u);
    }
}

// Three cells along each axis, the fewest a periodic axis may have: the cells ahead of a cell then
// wrap, and a stencil's cells on one image follow each other in the cell index across the rows of
// the grid, where the search takes them as one run.
TEST(NeighbourList, MatchesBruteForceThreeCellsAcross) {
  NeighbourSettings s;
  s.skin = 4e-6;
  s.cutoff_relative = 0.01;
  const double cell = cell_size_for(18e-6, s);
  for (const bool periodic : {false, true}) {
    SCOPED_TRACE(periodic ? "periodic" : "walled");
    ParticleStore p = test::random_gas(50, 3.05 * cell, 5, 0.0, 0.0);
    const Domain box{
        {0, 0, 0}, {3.05 * cell, 3.05 * cell, 3.05 * cell}, {periodic, periodic, false}};
    EXPECT_GT(expect_brute_force_list(p, box, s), 20u);
  }
}

// Rows split into contiguous thread ranges are then slabs across the longest extent, and a
// partner lies a slab's face of cells ahead in memory, not a whole layer's.
TEST(NeighbourList, ResortLaysTheLongestSpanSlowest) {
  for (const int long_axis : {0, 1, 2}) {
    SCOPED_TRACE("long axis " + std::to_string(long_axis));
    auto [p, box] = gas_along(200, 0.3e-3, long_axis, 4, {true, true, false});
    const NeighbourSettings settings;
    NeighbourList list;
    list.build(p, box, settings);
    const double cell =
        box.length(long_axis) /
        std::floor(box.length(long_axis) / cell_size_for(p.largest_radius(), settings));
    for (std::size_t k = 1; k < p.size(); ++k)
      EXPECT_LE(std::floor(p.position[k - 1][long_axis] / cell),
                std::floor(p.position[k][long_axis] / cell))
          << "particle " << k;
  }
}

// The list's reach for two equal spheres, R* = r / 2, is where the build's division-free bound
// (R* at most (ri + rj) / 4) is tight: a pair a part in 10^12 inside is listed, one outside not.
TEST(NeighbourList, ListsAPairOfEqualSpheresUpToTheReachExactly) {
  for (const double cutoff_relative : {0.0, 0.5, 2.0})
    for (const double radius : {5e-6, 20e-6})
      for (const double side : {-1.0, 1.0}) {
        NeighbourSettings s;
        s.skin = 3e-6;
        s.cutoff_relative = cutoff_relative;
        s.cutoff_absolute = 1e-6;
        const double reach = 2 * radius + cutoff_relative * radius / 2 + s.cutoff_absolute + s.skin;
        ParticleStore p;
        p.add(1, {100e-6, 100e-6, 100e-6}, radius, 4430.0, {});
        p.add(2, {100e-6 + reach * (1 + side * 1e-12), 100e-6, 100e-6}, radius, 4430.0, {});
        const Domain box{{0, 0, 0}, {300e-6, 300e-6, 300e-6}, {false, false, false}};
        NeighbourList list;
        list.build(p, box, s);
        EXPECT_EQ(list.pair_count(), side < 0 ? 1u : 0u)
            << "cutoff_relative " << cutoff_relative << ", radius " << radius << ", side " << side;
      }
}

TEST(NeighbourList, ResortOrdersParticlesByCellAndKeepsTheirData) {
  ParticleStore p = test::random_gas(200, 0.3e-3, 4, 0.1, 0.0);
  const ParticleStore before = p;
  const Domain box{{0, 0, 0}, {0.3e-3, 0.3e-3, 0.3e-3}, {true, true, true}};
  NeighbourList list;
  const auto order = list.build(p, box, NeighbourSettings{});
  ASSERT_EQ(order.size(), p.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_EQ(p.id[k], before.id[order[k]]);
    EXPECT_EQ(p.velocity[k], before.velocity[order[k]]);
  }
}

// A loaded list is checked before its rows are used: rows that run backwards would send
// refresh_owners() past the end of `owner` (the checkpoint fuzz target's second finding).
TEST(NeighbourList, ALoadedListWhoseRowsRunBackwardsIsRefused) {
  NeighbourList damaged;
  damaged.row_start = {0, 3, 1, 2};
  damaged.partner = {1, 2};
  damaged.image = {13, 13};
  damaged.touching = {0, 0};
  damaged.history.resize(2);
  std::stringstream bytes(std::ios::in | std::ios::out | std::ios::binary);
  BinaryWriter writer(bytes);
  damaged.save(writer);
  BinaryReader reader(bytes, "rows.bin");
  NeighbourList loaded;
  try {
    loaded.load(reader);
    FAIL() << "rows 0..3, 3..1 were taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("rows.bin: inconsistent neighbour list"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace spreadsim::dem
