// Two-particle and particle-wall impacts against the analytic linear spring-dashpot and Hertz
// solutions and the rigid-body impulse result (Chung & Ooi 2011, Granular Matter 13:643, tests 2
// and 6), with the linear law and with Hertz-Mindlin.
#include <gtest/gtest.h>

#include <algorithm>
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
  s.time_step = default_time_step(m, test::sphere_mass(radius)) / refinement;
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
  double largest_overlap = 0.0;
};

// Particle 1 flies at `speed` towards particle 2 at rest (head-on along x).
ImpactResult head_on_pair(const Material& m, double speed, double refinement = 20) {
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
    const auto& q = sim.particles();
    result.largest_overlap =
        std::max(result.largest_overlap, 2 * radius - norm(q.position[1] - q.position[0]));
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
  const ImpactResult r = head_on_pair(test::plain_material(e), speed, 40);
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
    result.largest_overlap =
        std::max(result.largest_overlap, radius - sim.particles().position[0].z);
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

// ---- Hertz-Mindlin ------------------------------------------------------------------------------

// E = 1 GPa and nu = 0.3 against the study's 15 um particles: contacts of 20 to 50 steps at the
// default step, overlaps under 2 % of the radius up to 1 m/s.
Material hertz_mindlin(double restitution, bool tension_cutoff) {
  Material m = test::plain_material(restitution);
  m.normal_model = NormalModel::hertz;
  m.tangential_model = TangentialModel::mindlin;
  m.youngs_modulus_pa = 1e9;
  m.poisson_ratio = 0.3;
  m.tension_cutoff = tension_cutoff;
  return m;
}

// Elastic Hertz impact at speed v (Johnson 1985, 11.3): the largest overlap
// (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), the contact time 2.9432 times it over v.
struct HertzImpact {
  double largest_overlap, contact_time;
};
HertzImpact hertz_impact(const Material& m, double effective_mass, double effective_radius,
                         double v) {
  const double e_star = m.youngs_modulus_pa / (2 * (1 - m.poisson_ratio * m.poisson_ratio));
  const double overlap =
      std::pow(15 * effective_mass * v * v / (16 * e_star * std::sqrt(effective_radius)), 0.4);
  return {overlap, 2.9432 * overlap / v};
}

TEST(HertzWallImpact, ElasticContactTimeAndLargestOverlapAreHertzs) {
  const Material m = hertz_mindlin(1.0, false);
  for (const double v : {0.01, 0.1, 1.0}) {
    const ImpactResult r = wall_impact(m, {0, 0, -v});
    const HertzImpact expected = hertz_impact(m, test::sphere_mass(radius), radius, v);
    EXPECT_NEAR(r.largest_overlap, expected.largest_overlap, 2e-3 * expected.largest_overlap) << v;
    EXPECT_NEAR(r.contact_time, expected.contact_time, 0.01 * expected.contact_time) << v;
    EXPECT_NEAR(r.velocity_after.z / v, 1.0, 1e-3) << v;
  }
}

TEST(HertzPairImpact, ElasticContactTimeAndLargestOverlapAreHertzs) {
  const Material m = hertz_mindlin(1.0, false);
  const double v = 0.2;
  const ImpactResult r = head_on_pair(m, v);
  const HertzImpact expected = hertz_impact(m, 0.5 * test::sphere_mass(radius), 0.5 * radius, v);
  EXPECT_NEAR(r.largest_overlap, expected.largest_overlap, 2e-3 * expected.largest_overlap);
  EXPECT_NEAR(r.contact_time, expected.contact_time, 0.01 * expected.contact_time);
  EXPECT_NEAR(r.velocity_after.x / v, 1.0, 1e-3);
}

// The restitution a Hertz contact gives is the material's at every impact speed, with and without
// the tension cut-off (the damping is solved for each).
class HertzRestitution : public ::testing::TestWithParam<bool> {};

TEST_P(HertzRestitution, EqualsTheInputFromOneCentimetreToOneMetrePerSecond) {
  for (const double e : {0.2, 0.5, 0.9})
    for (const double v : {0.01, 0.1, 1.0}) {
      const ImpactResult r = wall_impact(hertz_mindlin(e, GetParam()), {0, 0, -v});
      EXPECT_NEAR(r.velocity_after.z / v, e, 3e-3) << "e = " << e << ", v = " << v;
    }
}

INSTANTIATE_TEST_SUITE_P(TensionCutoff, HertzRestitution, ::testing::Bool());

// Gross sliding gives the same impulse result whatever the law: Mindlin's spring is capped at
// mu F_n through the whole contact.
TEST(HertzWallImpact, ObliqueImpactInGrossSlidingFollowsTheImpulseResult) {
  Material m = hertz_mindlin(0.5, true);
  m.friction = 0.3;
  const double vn = 0.05, vt = 0.5;
  const ImpactResult r = wall_impact(m, {vt, 0, -vn});
  const double dvn = r.velocity_after.z + vn;
  EXPECT_NEAR(r.velocity_after.z / vn, 0.5, 3e-3);
  EXPECT_NEAR(r.velocity_after.x, vt - m.friction * dvn, 2e-3 * m.friction * dvn);
  EXPECT_NEAR(r.angular_velocity_after.y, 2.5 * m.friction * dvn / radius,
              3e-3 * 2.5 * m.friction * dvn / radius);
}

}  // namespace
}  // namespace spreadsim::dem
