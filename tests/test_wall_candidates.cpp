// Plane walls check only their candidates (dem/body_candidates.hpp): a floor that rises into a
// slow gas like a piston and a lid that comes down, run with and without candidate lists. The
// walls move half a skin in about 30 steps, so their lists are made again between neighbour
// builds, and a list that left out a particle that could reach a wall in time would change when
// the contact starts.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace spreadsim::dem {
namespace {

struct Squeeze {
  ParticleStore particles;
  std::size_t wall_contacts = 0;  // particle-steps with a wall within a tenth of a radius
  std::size_t floor_candidates = 0, lid_candidates = 0;
};

Squeeze squeeze(bool candidate_lists) {
  Material m = test::plain_material(0.5);
  m.friction = 0.5;
  m.surface_energy_j_m2 = 0.64e-3;  // adhesion widens the reach
  SimulationSettings s = test::box_settings(m, 1e-3, true);
  s.domain.periodic = {true, true, false};
  s.candidate_lists = candidate_lists;
  const std::vector<PlaneWall> walls{{{0, 0, 0}, {0, 0, 1}, {0, 0, 0.05}, m.friction, 1.0},
                                     {{0, 0, 1e-3}, {0, 0, -1}, {0, 0, -0.05}, m.friction, 1.0}};
  Simulation sim(s, test::random_gas(300, 1e-3, 11, 0.01), walls);
  Squeeze out;
  for (int chunk = 0; chunk < 30; ++chunk) {
    sim.run(100);
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      for (const PlaneWall& wall : walls)
        out.wall_contacts += wall.height_of(p.position[i], sim.time()) < 1.1 * p.radius[i];
  }
  out.particles = sim.particles();
  out.floor_candidates = sim.candidate_count(0);
  out.lid_candidates = sim.candidate_count(1);
  return out;
}

TEST(PlaneWall, CandidateListsChangeNothingButHowManyParticlesAWallChecks) {
  const Squeeze with = squeeze(true), without = squeeze(false);
  ASSERT_GT(with.wall_contacts, 0u);
  EXPECT_EQ(with.wall_contacts, without.wall_contacts);
  test::expect_same_particles(with.particles, without.particles);
  for (const std::size_t count : {without.floor_candidates, without.lid_candidates})
    EXPECT_EQ(count, without.particles.size());
  for (const std::size_t count : {with.floor_candidates, with.lid_candidates}) {
    EXPECT_GT(count, 0u);
    EXPECT_LT(count, with.particles.size() / 2);
  }
}

}  // namespace
}  // namespace spreadsim::dem
