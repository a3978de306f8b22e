// A collision across a periodic face is the same collision as in the middle of the box.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace spreadsim::dem {
namespace {

constexpr double radius = 15e-6, size = 1e-3;

// Two particles approach along `axis`, centred on `meeting_point` (which may wrap).
std::pair<Vec3, Vec3> collide_along(int axis, double meeting_point) {
  Material m = test::plain_material(0.6);
  ParticleStore p;
  Vec3 a{500e-6, 500e-6, 500e-6}, b = a;
  a[axis] = meeting_point - radius - 2e-6;
  b[axis] = meeting_point + radius + 2e-6;
  Vec3 va{}, vb{};
  va[axis] = 0.05;
  vb[axis] = -0.02;
  const dem::Domain box{{0, 0, 0}, {size, size, size}, {true, true, true}};
  p.add(1, box.wrapped(a), radius, 4430.0, va);
  p.add(2, box.wrapped(b), radius, 4430.0, vb);
  Simulation sim(test::box_settings(m, size, true), std::move(p), {});
  sim.run(3000);
  const auto& q = sim.particles();
  const std::size_t first = q.id[0] == 1 ? 0 : 1;
  return {q.velocity[first], q.velocity[1 - first]};
}

TEST(Periodic, ContactAcrossEachPeriodicFaceMatchesTheInteriorCollision) {
  for (int axis = 0; axis < 3; ++axis) {
    const auto [inside_a, inside_b] = collide_along(axis, 500e-6);
    const auto [across_a, across_b] = collide_along(axis, 0.0);
    EXPECT_LT(inside_a[axis], 0.0) << "the interior collision must happen (axis " << axis << ")";
    EXPECT_NEAR(across_a[axis], inside_a[axis], 1e-9) << "axis " << axis;
    EXPECT_NEAR(across_b[axis], inside_b[axis], 1e-9) << "axis " << axis;
    // Momentum is conserved through the periodic contact.
    EXPECT_NEAR(across_a[axis] + across_b[axis], 0.05 - 0.02, 1e-12);
  }
}

TEST(Periodic, PositionsAreWrappedBackIntoTheBox) {
  Material m = test::plain_material(1.0);
  ParticleStore p;
  p.add(1, {size - radius, 500e-6, 500e-6}, radius, 4430.0, {1.0, 0, 0});
  auto settings = test::box_settings(m, size, true);
  Simulation sim(settings, std::move(p), {});
  sim.run(static_cast<std::int64_t>(1.5e-3 / sim.time_step()));  // flies 1.5 box lengths
  const double x = sim.particles().position[0].x;
  EXPECT_GE(x, -0.5 * settings.neighbours.skin);
  EXPECT_LE(x, size + 0.5 * settings.neighbours.skin);
}

}  // namespace
}  // namespace spreadsim::dem
