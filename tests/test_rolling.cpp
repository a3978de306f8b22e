// Rolling resistance: a sphere rolling on a floor stops after s = 0.7 v^2 / (mu_r g), since the
// kinetic energy 0.7 m v^2 of rolling is dissipated by the moment mu_r m g R over s / R radians.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace spreadsim::dem {
namespace {

constexpr double radius = 15e-6, speed = 0.01, g = 9.81;

struct RollOutcome {
  double distance;
  double final_speed;
};

RollOutcome roll(Material m, double duration) {
  m.friction = 0.8;
  m.surface_energy_j_m2 = 0.0;
  m.tension_cutoff = true;
  m.restitution = 0.4;
  const double mass = test::sphere_mass(radius);
  const double rest_overlap = mass * g / m.normal_stiffness_n_m;
  ParticleStore p;
  p.add(1, {100e-6, 500e-6, radius - rest_overlap}, radius, 4430.0, {speed, 0, 0},
        {0, speed / radius, 0});
  const PlaneWall floor{{0, 0, 0}, {0, 0, 1}, {}, m.friction, 1.0};
  auto settings = test::box_settings(m, 1e-3, false, {0, 0, -g});
  Simulation sim(settings, std::move(p), {floor});
  sim.run(static_cast<std::int64_t>(duration / sim.time_step()));
  return {sim.particles().position[0].x - 100e-6, norm(sim.particles().velocity[0])};
}

TEST(Rolling, CoulombRollingResistanceStopsAtTheEnergyDistance) {
  Material m;
  m.rolling_model = RollingModel::coulomb;
  const double expected = 0.7 * speed * speed / (m.rolling_friction * g);
  const double stop_time = 1.4 * speed / (m.rolling_friction * g);
  const RollOutcome r = roll(m, 1.3 * stop_time);
  EXPECT_NEAR(r.distance, expected, 0.02 * expected);
  EXPECT_LT(r.final_speed, 1e-3 * speed);
}

TEST(Rolling, ViscousRollingResistanceAboveTheReferenceSpeedActsLikeCoulomb) {
  Material m;
  m.rolling_model = RollingModel::viscous;
  m.rolling_reference_speed_m_s = 1e-5;  // |v_r| >> v_ref for most of the roll
  const double expected = 0.7 * speed * speed / (m.rolling_friction * g);
  const double stop_time = 1.4 * speed / (m.rolling_friction * g);
  const RollOutcome r = roll(m, 1.3 * stop_time);
  EXPECT_NEAR(r.distance, expected, 0.03 * expected);
  EXPECT_LT(r.final_speed, 0.02 * speed);
}

TEST(Rolling, WithoutRollingResistanceTheSphereKeepsRolling) {
  Material m;
  m.rolling_model = RollingModel::none;
  const double duration = 0.01;
  const RollOutcome r = roll(m, duration);
  EXPECT_NEAR(r.final_speed, speed, 1e-3 * speed);
  EXPECT_NEAR(r.distance, speed * duration, 2e-3 * speed * duration);
}

}  // namespace
}  // namespace spreadsim::dem
