// Adhesion pull-off: a particle under a ceiling stays attached below the critical gravity
// 4 pi gamma R / m and falls above it; the wall's surface-energy factor scales that limit, and a
// ceiling of its own material holds by the pair's surface energy.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>

#include "test_support.hpp"

namespace spreadsim::dem {
namespace {

constexpr double radius = 15e-6, ceiling = 900e-6;

double critical_gravity(const Material& m, double factor) {
  return 4 * std::numbers::pi * factor * m.surface_energy_j_m2 * radius / test::sphere_mass(radius);
}

// Distance the particle has dropped from the ceiling after `duration`; the ceiling is of the
// powder's material with the surface-energy factor, or has the contact constants `own`.
double drop_after(double gravity, double factor, double duration = 2e-3,
                  std::optional<ContactParameters> own = std::nullopt) {
  Material m;  // the study's material with adhesion
  ParticleStore p;
  p.add(1, {500e-6, 500e-6, ceiling - radius}, radius, 4430.0);
  const PlaneWall top{{0, 0, ceiling}, {0, 0, -1}, {}, m.friction, factor, own};
  Simulation sim(test::box_settings(m, 1e-3, false, {0, 0, -gravity}), std::move(p), {top});
  sim.run(static_cast<std::int64_t>(duration / sim.time_step()));
  return ceiling - radius - sim.particles().position[0].z;
}

TEST(Adhesion, ParticleHangsBelowCriticalGravityAndFallsAbove) {
  const double g_crit = critical_gravity(Material{}, 1.0);
  EXPECT_GT(g_crit, 9.81 * 100);  // the study's powder is strongly cohesive
  EXPECT_LT(std::abs(drop_after(0.95 * g_crit, 1.0)), 1e-6);
  EXPECT_GT(drop_after(1.05 * g_crit, 1.0), 10e-6);
}

TEST(Adhesion, WallSurfaceEnergyFactorScalesThePullOff) {
  const double g_crit_tenth = critical_gravity(Material{}, 0.1);
  EXPECT_LT(std::abs(drop_after(0.95 * g_crit_tenth, 0.1)), 1e-6);
  EXPECT_GT(drop_after(1.05 * g_crit_tenth, 0.1), 10e-6);
}

// A coating of a hundredth of the powder's surface energy: the pair holds by the geometric mean,
// a tenth; a pair value set for it holds by that.
TEST(Adhesion, CeilingOfItsOwnMaterialHoldsByThePairsSurfaceEnergy) {
  const Material powder;
  Material coating = powder;
  coating.surface_energy_j_m2 = 0.01 * powder.surface_energy_j_m2;
  const ContactParameters mixed = derive_pair_parameters(powder, coating);
  const double g_tenth = critical_gravity(powder, 0.1);
  EXPECT_LT(std::abs(drop_after(0.95 * g_tenth, 1.0, 2e-3, mixed)), 1e-6);
  EXPECT_GT(drop_after(1.05 * g_tenth, 1.0, 2e-3, mixed), 10e-6);
  PairValues set;
  set.surface_energy_j_m2 = 0.3 * powder.surface_energy_j_m2;
  const ContactParameters given = derive_pair_parameters(powder, coating, set);
  const double g_set = critical_gravity(powder, 0.3);
  EXPECT_LT(std::abs(drop_after(0.95 * g_set, 1.0, 2e-3, given)), 1e-6);
  EXPECT_GT(drop_after(1.05 * g_set, 1.0, 2e-3, given), 10e-6);
}

// Two particles in adhesive contact: the pair is held in overlap where k delta = 4 pi gamma R*.
TEST(Adhesion, PairSettlesAtTheDmtEquilibriumOverlap) {
  Material m;
  m.rolling_friction = 0.0;
  ParticleStore p;
  p.add(1, {400e-6, 500e-6, 500e-6}, radius, 4430.0);
  p.add(2, {400e-6 + 2 * radius, 500e-6, 500e-6}, radius, 4430.0);
  Simulation sim(test::box_settings(m, 1e-3, false), std::move(p), {});
  sim.run(20000);
  const auto& q = sim.particles();
  const double overlap = 2 * radius - norm(q.position[1] - q.position[0]);
  const double expected = 4 * std::numbers::pi * m.surface_energy_j_m2 * (radius / 2) / 0.34;
  EXPECT_NEAR(overlap, expected, 1e-3 * expected);
}

}  // namespace
}  // namespace spreadsim::dem
