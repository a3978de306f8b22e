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
  m.translations.push_back(LinearOscillation{{0, 1, 0}, 87e-6, 477.0, {}});
  m.translations.push_back(LinearOscillation{{0, 0, 1}, 5e-6, 100.0, {}});
  m.rotations.push_back(Rotation{-20.0, {}});
  m.rotations.push_back(AngularOscillation{pi / 180, 477.0, {}});
  return m;
}

TEST(Motion, VelocitiesAreTheTimeDerivativesOfPositionsAndAngles) {
  const BodyMotion m = combined();
  const double h = 1e-8;
  for (const double t : {0.0013, 0.1, 0.25, 0.3999}) {
    const BodyState s = m.at(t), before = m.at(t - h), after = m.at(t + h);
    const Vec3 numeric = (1.0 / (2 * h)) * (after.position - before.position);
    EXPECT_NEAR(norm(numeric - s.velocity), 0.0, 1e-6 * norm(s.velocity)) << "t = " << t;
    EXPECT_NEAR((after.angle - before.angle) / (2 * h), s.angular_velocity,
                1e-6 * std::abs(s.angular_velocity));
  }
}

TEST(Motion, APhasedOscillationIsTheShiftedSineInsideItsWindowAndNothingBeforeIt) {
  // A vertical vibration a quarter period ahead of a transverse one: z = A cos(w tau).
  const ActiveWindow window{0.1, 0.3};
  const LinearOscillation vertical{{0, 0, 1}, 5e-6, 250.0, window, pi / 2};
  const AngularOscillation turning{pi / 180, 250.0, window, -pi / 6};
  const double w = 2 * pi * 250.0;
  EXPECT_EQ(norm(vertical.displacement(0.0999)), 0.0);
  EXPECT_EQ(norm(vertical.velocity_at(0.0999)), 0.0);
  EXPECT_EQ(turning.angle(0.0999), 0.0);
  for (const double tau : {0.0, 1e-4, 1.3e-3, 0.0917}) {
    const double t = 0.1 + tau;
    EXPECT_NEAR(vertical.displacement(t).z, 5e-6 * std::cos(w * tau), 1e-18) << tau;
    EXPECT_NEAR(vertical.velocity_at(t).z, -5e-6 * w * std::sin(w * tau), 1e-12) << tau;
    EXPECT_NEAR(turning.angle(t), pi / 180 * std::sin(w * tau - pi / 6), 1e-15) << tau;
    EXPECT_NEAR(turning.rate(t), pi / 180 * w * std::cos(w * tau - pi / 6), 1e-10) << tau;
  }
  // After the window the body holds where it was, at rest.
  EXPECT_NEAR(vertical.displacement(0.35).z, 5e-6 * std::cos(w * 0.2), 1e-18);
  EXPECT_EQ(norm(vertical.velocity_at(0.35)), 0.0);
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

TEST(Motion, SmoothTraverseStartsAndStopsAtRestAndCoversItsDistance) {
  const SmoothTraverse lift{{0, 0, 2e-3}, 0.1, 0.3};
  EXPECT_EQ(lift.displacement(0.05).z, 0.0);
  EXPECT_EQ(lift.velocity_at(0.1).z, 0.0);
  EXPECT_NEAR(lift.displacement(0.2).z, 1e-3, 1e-18);
  EXPECT_NEAR(lift.velocity_at(0.2).z, 0.5 * pi * 2e-3 / 0.2, 1e-15);  // the peak, mid-way
  EXPECT_NEAR(lift.velocity_at(0.3 - 1e-9).z, 0.0, 1e-9);
  EXPECT_NEAR(lift.displacement(0.7).z, 2e-3, 1e-18);
  EXPECT_EQ(lift.velocity_at(0.7).z, 0.0);
  const double h = 1e-8;
  for (const double t : {0.11, 0.17, 0.29})
    EXPECT_NEAR((lift.displacement(t + h).z - lift.displacement(t - h).z) / (2 * h),
                lift.velocity_at(t).z, 1e-7);
}

TEST(Motion, WindowedLawsRunOnTheirOwnClockAndHoldWhenStopped) {
  const ActiveWindow spread{0.2, 0.5};
  const LinearOscillation shake{{0, 1, 0}, 87e-6, 477.0, spread};
  EXPECT_EQ(shake.displacement(0.1).y, 0.0);
  EXPECT_EQ(shake.velocity_at(0.1).y, 0.0);
  EXPECT_NEAR(shake.velocity_at(0.2).y, 2 * pi * 477 * 87e-6, 1e-12);  // sin phase starts at 0
  EXPECT_NEAR(shake.displacement(0.25).y, 87e-6 * std::sin(2 * pi * 477 * 0.05), 1e-15);
  EXPECT_EQ(shake.displacement(0.9).y, shake.displacement(0.5).y);  // held where it stopped
  EXPECT_EQ(shake.velocity_at(0.9).y, 0.0);
  const Rotation spin{-20.0, spread};
  EXPECT_EQ(spin.angle(0.1), 0.0);
  EXPECT_NEAR(spin.angle(0.3), -2.0, 1e-15);
  EXPECT_NEAR(spin.angle(0.8), -6.0, 1e-14);
  EXPECT_EQ(spin.rate(0.8), 0.0);
  const AngularOscillation rock{pi / 180, 477.0, spread};
  EXPECT_EQ(rock.rate(0.6), 0.0);
  EXPECT_NEAR(rock.rate(0.2), pi / 180 * 2 * pi * 477, 1e-12);
  const double h = 1e-8;
  for (const double t : {0.21, 0.333, 0.49}) {
    EXPECT_NEAR((shake.displacement(t + h).y - shake.displacement(t - h).y) / (2 * h),
                shake.velocity_at(t).y, 1e-6 * 0.26);
    EXPECT_NEAR((rock.angle(t + h) - rock.angle(t - h)) / (2 * h), rock.rate(t), 1e-6 * 52.3);
  }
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
