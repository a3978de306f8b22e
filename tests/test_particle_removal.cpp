// Removing particles that leave the keep regions: they go at the next neighbour rebuild, and the
// others carry on exactly as if the removed ones had never been there (their pair and wall
// contact histories survive the renumbering).
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace spreadsim::dem {
namespace {

constexpr double radius = 15e-6;

// Two particles touching each other and the floor, pushed sideways so that friction builds up
// spring history in both contacts; optionally a third one flying off in +x.
Simulation pair_on_floor(bool with_runaway) {
  Material m;  // the study's law: friction, rolling resistance and adhesion
  auto settings = test::box_settings(m, 1e-3, false, {0, 0, -9.81});
  settings.keep_regions = {Bounds{{-1.0, -1.0, -1.0}, {0.6e-3, 1.0, 1.0}}};
  ParticleStore p;
  if (with_runaway) p.add(3, {0.5e-3, 0.5e-3, 0.5e-3}, radius, 4430.0, {0.5, 0.0, 0.0});
  p.add(1, {0.2e-3, 0.5e-3, radius - 0.1e-6}, radius, 4430.0, {0.01, 0.0, 0.0});
  p.add(2, {0.2e-3 + 2 * radius - 0.2e-6, 0.5e-3, radius - 0.1e-6}, radius, 4430.0);
  return Simulation(settings, std::move(p), {{{0, 0, 0}, {0, 0, 1}, {}, m.friction, 1.0}});
}

std::vector<Vec3> positions_by_id(const Simulation& sim) {
  std::vector<Vec3> out(4);
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    out[sim.particles().id[i]] = sim.particles().position[i];
  return out;
}

TEST(ParticleRemoval, LeavingTheKeepRegionsRemovesAParticleAndNothingElseChanges) {
  Simulation with = pair_on_floor(true), without = pair_on_floor(false);
  const std::int64_t steps = 3000;  // the runaway passes x = 0.6 mm after about 100 steps
  with.run(steps);
  without.run(steps);
  EXPECT_EQ(with.particles().size(), 2u);
  EXPECT_EQ(with.counters().particles_removed, 1);
  EXPECT_EQ(without.counters().particles_removed, 0);
  const auto a = positions_by_id(with), b = positions_by_id(without);
  for (int id : {1, 2}) EXPECT_EQ(a[id], b[id]) << "particle " << id;
  EXPECT_GT(without.touching_pairs(), 0u);  // the pair stayed in contact, its history in use
}

// A run's particle-steps (its metrics' rate) count the particles present at each step, not those
// at its start.
TEST(ParticleRemoval, ARunCountsTheParticlesPresentAtEachStep) {
  Simulation in_one_call = pair_on_floor(true), step_by_step = pair_on_floor(true);
  const std::int64_t steps = 3000;
  std::int64_t counted = 0;
  for (std::int64_t s = 0; s < steps; ++s) {
    step_by_step.step();
    counted += static_cast<std::int64_t>(step_by_step.particles().size());
  }
  ASSERT_EQ(step_by_step.counters().particles_removed, 1);
  EXPECT_LT(counted, 3 * steps);
  EXPECT_EQ(in_one_call.run(steps), counted);
}

TEST(ParticleRemoval, NoKeepRegionsKeepsEveryParticle) {
  Material m;
  ParticleStore p;
  p.add(1, {0.5e-3, 0.5e-3, 0.5e-3}, radius, 4430.0, {2.0, 0.0, 0.0});
  Simulation sim(test::box_settings(m, 1e-3, false), std::move(p), {});
  sim.run(1000);  // far outside the box by now
  EXPECT_EQ(sim.particles().size(), 1u);
}

}  // namespace
}  // namespace spreadsim::dem
