// Two-particle and particle-wall impacts against the analytic linear spring-dashpot solution and
// the rigid-body impulse result (Chung & Ooi 2011, Granular Matter 13:643, tests 2 and 6).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_support.hpp"

namespace spreadsim::dem {
namespace {

constexpr double radius = 15e-6;

// A fraction of the default step, so that the discrete contact start and end cost less than the
// tolerances below.
SimulationSettings fine_step_settings(const Material& m, double refinement = 20) {
  SimulationSettings s = test::box_settings(m, 1e-3, false);
  s.time_step = default_time_step(test::sphere_mass(radius), m.normal_stiffness_n_m) / refinement;
  return s;
}

// Contact duration of a linear spring-dashpot: pi / sqrt(k/m* - (d/(2m*))^2).
double contact_duration(double restitution, double k, double effective_mass) {
  const double d = restitution_damping_factor(restitution, k) * std::sqrt(effective_mass);
  return std::numbers::pi /
         std::sqrt(k / effective_mass - d * d / (4 * effective_mass * effective_mass));
}

struct ImpactResult {
  Vec3 velocity_after, angular_velocity_after;
  double contact_time = 0.0;
};

// Particle 1 flies at `speed` towards particle 2 at rest (head-on along x).
ImpactResult head_on_pair(double restitution, double speed, double refinement = 20) {
  const dem::Material m = test::plain_material(restitution);
  ParticleStore p;
  p.add(1, {400e-6, 500e-6, 500e-6}, radius, 4430.0, {speed, 0, 0});
  p.add(2, {400e-6 + 2 * radius + 1e-7, 500e-6, 500e-6}, radius, 4430.0);
  Simulation sim(fine_step_settings(m, refinement), std::move(p), {});
  ImpactResult result;
  bool started = false;
  for (int s = 0; s < 200000; ++s) {
    sim.step();
    const bool touching = sim.touching_pairs() > 0;
    if (touching) result.contact_time += sim.time_step();
    started = started || touching;
    if (started && !touching) break;
  }
  const auto& q = sim.particles();
  const std::size_t second = q.id[0] == 2 ? 0 : 1;
  result.velocity_after = q.velocity[second] - q.velocity[1 - second];  // separation velocity
  return result;
}

class PairImpact : public ::testing::TestWithParam<double> {};

TEST_P(PairImpact, RestitutionAndContactDurationMatchTheLinearSpringDashpot) {
  const double e = GetParam();
  const double speed = 0.05;
  // 40 times finer than the default step (about 560 steps per contact): the half-step velocity
  // seen by the dashpot and the discrete contact start then cost less than 1e-3 in e.
  const ImpactResult r = head_on_pair(e, speed, 40);
  EXPECT_NEAR(r.velocity_after.x / speed, e, 1.5e-3);
  const double m_star = 0.5 * test::sphere_mass(radius);
  EXPECT_NEAR(r.contact_time, contact_duration(e, 0.34, m_star), 0.01 * r.contact_time);
}

INSTANTIATE_TEST_SUITE_P(Restitution, PairImpact, ::testing::Values(0.1, 0.4, 0.8, 1.0));

// A sphere dropped onto a wall without gravity: normal restitution against a wall (m* = m).
ImpactResult wall_impact(const Material& material, const Vec3& velocity, double steps_limit = 1e6) {
  ParticleStore p;
  p.add(1, {500e-6, 500e-6, radius + 1e-7}, radius, 4430.0, velocity);
  PlaneWall floor{{0, 0, 0}, {0, 0, 1}, {}, material.friction, 1.0};
  Simulation sim(fine_step_settings(material), std::move(p), {floor});
  ImpactResult result;
  bool started = false;
  for (int s = 0; s < steps_limit; ++s) {
    sim.step();
    const bool touching = sim.particles().position[0].z < radius;
    if (touching) result.contact_time += sim.time_step();
    started = started || touching;
    if (started && !touching) break;
  }
  result.velocity_after = sim.particles().velocity[0];
  result.angular_velocity_after = sim.particles().angular_velocity[0];
  return result;
}

TEST(WallImpact, NormalRestitutionEqualsE) {
  for (double e : {0.2, 0.4, 0.9}) {
    const ImpactResult r = wall_impact(test::plain_material(e), {0, 0, -0.05});
    EXPECT_NEAR(r.velocity_after.z / 0.05, e, 2e-3) << "e = " << e;
    EXPECT_NEAR(r.contact_time, contact_duration(e, 0.34, test::sphere_mass(radius)),
                0.01 * r.contact_time);
  }
}

// Oblique impact in gross sliding: the tangential impulse is mu times the normal impulse, so the
// tangential velocity drops by mu dv_n and the spin becomes 5 mu dv_n / (2R) (I = 0.4 m R^2).
// The impact is slow enough that the lever R - delta/2 differs from R by less than 0.1 %.
TEST(WallImpact, ObliqueImpactInGrossSlidingFollowsTheImpulseResult) {
  Material m = test::plain_material(0.5);
  m.friction = 0.3;
  m.tension_cutoff = true;
  const double vn = 0.005, vt = 0.05;  // tangential speed far above what friction can stop
  const ImpactResult r = wall_impact(m, {vt, 0, -vn});
  const double dvn = r.velocity_after.z + vn;
  EXPECT_GT(dvn, 1.2 * vn);
  EXPECT_NEAR(r.velocity_after.x, vt - m.friction * dvn, 1e-3 * m.friction * dvn);
  EXPECT_NEAR(r.angular_velocity_after.y, 2.5 * m.friction * dvn / radius,
              3e-3 * 2.5 * m.friction * dvn / radius);
  EXPECT_NEAR(r.velocity_after.y, 0.0, 1e-12);
}

// At a small incidence the contact sticks and ends rolling: v_t = R w within the spring's memory.
TEST(WallImpact, SmallIncidenceEndsCloseToRolling) {
  Material m = test::plain_material(0.5);
  m.friction = 0.8;
  m.tension_cutoff = true;
  const ImpactResult r = wall_impact(m, {0.005, 0, -0.05});
  EXPECT_LT(r.velocity_after.x, 0.005);
  EXPECT_GT(r.angular_velocity_after.y, 0.0);
}

}  // namespace
}  // namespace spreadsim::dem
