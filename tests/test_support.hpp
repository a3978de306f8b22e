#pragma once
// Small builders shared by the physics tests.
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "dem/simulation.hpp"

namespace spreadsim::test {

// A material without adhesion, friction or rolling resistance; tests switch on what they need.
inline dem::Material plain_material(double restitution = 1.0) {
  dem::Material m;
  m.restitution = restitution;
  m.friction = 0.0;
  m.rolling_friction = 0.0;
  m.rolling_model = dem::RollingModel::none;
  m.surface_energy_j_m2 = 0.0;
  m.tension_cutoff = false;
  return m;
}

inline dem::SimulationSettings box_settings(const dem::Material& material, double size,
                                            bool periodic, Vec3 gravity = {}) {
  dem::SimulationSettings s;
  s.domain = {{0.0, 0.0, 0.0}, {size, size, size}, {periodic, periodic, periodic}};
  s.gravity = gravity;
  s.material = material;
  s.neighbours.skin = 5e-6;
  return s;
}

inline double sphere_mass(double radius, double density = 4430.0) {
  return density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

// Particles of radius 12-18 um at random non-overlapping positions inside [margin, size-margin]^3.
inline dem::ParticleStore random_gas(int count, double size, unsigned seed, double speed,
                                     double margin = 20e-6) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  dem::ParticleStore p;
  while (static_cast<int>(p.size()) < count) {
    const double r = 12e-6 + 6e-6 * unit(rng);
    const Vec3 x{margin + (size - 2 * margin) * unit(rng), margin + (size - 2 * margin) * unit(rng),
                 margin + (size - 2 * margin) * unit(rng)};
    bool free = true;
    for (std::size_t k = 0; k < p.size() && free; ++k)
      free = norm(p.position[k] - x) > p.radius[k] + r + 1e-6;
    if (!free) continue;
    const Vec3 v{speed * (2 * unit(rng) - 1), speed * (2 * unit(rng) - 1),
                 speed * (2 * unit(rng) - 1)};
    p.add(static_cast<std::int64_t>(p.size()) + 1, x, r, 4430.0, v);
  }
  return p;
}

// Two runs that must agree bit for bit: every particle where the other is, as fast and spinning
// as fast.
inline void expect_same_particles(const dem::ParticleStore& a, const dem::ParticleStore& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.position[i], b.position[i]) << "particle " << i;
    ASSERT_EQ(a.velocity[i], b.velocity[i]) << "particle " << i;
    ASSERT_EQ(a.angular_velocity[i], b.angular_velocity[i]) << "particle " << i;
  }
}

}  // namespace spreadsim::test
