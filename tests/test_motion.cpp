// Motion laws: values, derivatives (by central differences), composition and sign conventions.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "motion/motion_law.hpp"

namespace spreadsim::motion {
namespace {

constexpr double pi = std::numbers::pi;

BodyMotion combined() {
  BodyMotion m;
  m.origin = {-1e-3, 0.0, 5.1e-3};
  m.translations.push_back(Traverse{{25e-3, 0, 0}, 0.0, 0.4});
  m.translations.push_back(LinearOscillation{{0, 1, 0}, 87e-6, 477.0});
  m.translations.push_back(LinearOscillation{{0, 0, 1}, 5e-6, 100.0});
  m.rotations.push_back(Rotation{-20.0});
  m.rotations.push_back(AngularOscillation{pi / 180, 477.0});
  return m;
}

TEST(Motion, VelocitiesAreTheTimeDerivativesOfPositionsAndAngles) {
  const BodyMotion m = combined();
  const double h = 1e-8;
  for (const double t : {0.0013, 0.1, 0.25, 0.3999}) {
    const BodyState s = m.at(t), before = m.at(t - h), after = m.at(t + h);
    const Vec3 numeric = (1.0 / (2 * h)) * (after.position - before.position);
    EXPECT_NEAR(norm(numeric - s.velocity), 0.0, 1e-6 * norm(s.velocity)) << "t = " << t;
    EXPECT_NEAR((after.angle - before.angle) / (2 * h), s.angular_velocity, 1e-6 * std::abs(s.angular_velocity));
  }
}

TEST(Motion, ComposedLawsAddUp) {
  const BodyMotion m = combined();
  const double t = 0.01;
  const BodyState s = m.at(t);
  EXPECT_NEAR(s.position.x, -1e-3 + 25e-3 * t, 1e-15);
  EXPECT_NEAR(s.position.y, 87e-6 * std::sin(2 * pi * 477 * t), 1e-15);
  EXPECT_NEAR(s.angle, -20.0 * t + pi / 180 * std::sin(2 * pi * 477 * t), 1e-12);
  EXPECT_NEAR(s.velocity.y, 2 * pi * 477 * 87e-6 * std::cos(2 * pi * 477 * t), 1e-12);
}

TEST(Motion, TraverseHoldsStillOutsideItsInterval) {
  const Traverse lift{{0, 0, 1e-3}, 0.1, 0.3};
  EXPECT_EQ(lift.displacement(0.05).z, 0.0);
  EXPECT_NEAR(lift.displacement(0.2).z, 1e-4, 1e-18);
  EXPECT_NEAR(lift.displacement(0.5).z, 2e-4, 1e-18);
  EXPECT_EQ(lift.velocity_at(0.5).z, 0.0);
  EXPECT_EQ(lift.velocity_at(0.2).z, 1e-3);
}

TEST(Motion, CounterRotationMovesTheLowerSurfaceWithTheTraverse) {
  // Right-handed about +y: a negative rate turns the bottom point (0, 0, -R) towards +x.
  const Vec3 axis{0, 1, 0}, bottom{0, 0, -5e-3};
  const double omega = -10.0;
  const Vec3 surface_velocity = omega * cross(axis, bottom);
  EXPECT_GT(surface_velocity.x, 0.0);
  EXPECT_NEAR(surface_velocity.x, 10.0 * 5e-3, 1e-15);
  // rotate() agrees with the same convention.
  const Vec3 turned = rotate(bottom, axis, omega * 1e-6);
  EXPECT_GT(turned.x, 0.0);
}

TEST(Motion, RotateIsRodrigues) {
  const Vec3 v{1, 0, 0};
  const Vec3 r = rotate(v, {0, 0, 1}, pi / 2);
  EXPECT_NEAR(r.x, 0.0, 1e-15);
  EXPECT_NEAR(r.y, 1.0, 1e-15);
  EXPECT_NEAR(norm(rotate({0.3, -0.2, 0.9}, {0, 1, 0}, 1.234)), norm(Vec3{0.3, -0.2, 0.9}), 1e-15);
}

}  // namespace
}  // namespace spreadsim::motion

