// The half list holds every pair within reach plus skin exactly once, also across periodic faces.
#include <gtest/gtest.h>

#include <set>

#include "test_support.hpp"

namespace spreadsim::dem {
namespace {

Vec3 minimum_image(Vec3 d, const Domain& box) {
  for (int a = 0; a < 3; ++a)
    if (box.periodic[a]) d[a] -= box.length(a) * std::round(d[a] / box.length(a));
  return d;
}

TEST(NeighbourList, MatchesBruteForceIncludingPeriodicImages) {
  for (bool periodic : {false, true}) {
    const double size = 0.3e-3;
    ParticleStore p = test::random_gas(250, size, 9, 0.0, 0.0);
    const Domain box{{0, 0, 0}, {size, size, size}, {periodic, periodic, false}};
    NeighbourSettings s;
    s.skin = 4e-6;
    s.cutoff_relative = 0.01;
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
        const double reach = ri + rj + 0.01 * ri * rj / (ri + rj) + s.skin;
        if (norm(minimum_image(p.position[j] - p.position[i], box)) < reach) {
          ++expected;
          EXPECT_TRUE(listed.count(std::minmax(p.id[i], p.id[j]))) << "missing pair";
        }
      }
    EXPECT_EQ(listed.size(), expected);
    EXPECT_GT(expected, 30u);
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

}  // namespace
}  // namespace spreadsim::dem
