// Same inputs give the same result: bit-identical for one thread count, equal within summation
// order across thread counts, and independent of when particles are re-sorted (which moves the
// contact history with its pair).
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>

#include "test_support.hpp"

namespace spreadsim::dem {
namespace {

constexpr double size = 0.5e-3;

// A cohesive pile settling on a floor: many sticking contacts with history. Run in calls of
// `chunk` steps each (0: one call).
ParticleStore final_state(int threads, int resort_every, double skin, int steps = 1000,
                          int chunk = 0) {
  omp_set_num_threads(threads);
  Material m;
  auto settings = test::box_settings(m, size, false, {0, 0, -9.81});
  settings.domain.periodic = {true, true, false};
  settings.neighbours.resort_every_builds = resort_every;
  settings.neighbours.skin = skin;
  const PlaneWall floor{{0, 0, 0}, {0, 0, 1}, {}, 0.8, 1.0};
  Simulation sim(settings, test::random_gas(300, size, 5, 0.3), {floor});
  const int per_call = chunk > 0 ? chunk : steps;
  for (int done = 0; done < steps; done += per_call) sim.run(std::min(per_call, steps - done));
  EXPECT_GT(sim.counters().neighbour_builds, 3);
  ParticleStore p = sim.particles();
  // Put particles back in id order for comparison.
  std::vector<std::uint32_t> order(p.size());
  for (std::uint32_t k = 0; k < order.size(); ++k) order[p.id[k] - 1] = k;
  p.permute(order);
  omp_set_num_threads(omp_get_num_procs());
  return p;
}

double largest_difference(const ParticleStore& a, const ParticleStore& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max({worst, norm(a.position[i] - b.position[i]) / 1e-6,
                      norm(a.velocity[i] - b.velocity[i]) / 1e-3});
  return worst;
}

TEST(Determinism, SameThreadCountIsBitIdentical) {
  const ParticleStore a = final_state(2, 20, 5e-6), b = final_state(2, 20, 5e-6);
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.position[i], b.position[i]);
    ASSERT_EQ(a.angular_velocity[i], b.angular_velocity[i]);
  }
}

// Within a run, a step's closing half kick is done in the pass that opens the next step; a run
// of many steps must still be its steps one after the other, bit for bit.
TEST(Determinism, ARunInOneCallIsItsStepsOneAtATime) {
  const ParticleStore whole = final_state(2, 20, 5e-6);
  test::expect_same_particles(whole, final_state(2, 20, 5e-6, 1000, 1));
  test::expect_same_particles(whole, final_state(2, 20, 5e-6, 1000, 7));
}

TEST(Determinism, OneAndTwoThreadsAgree) {
  EXPECT_LT(largest_difference(final_state(1, 20, 5e-6), final_state(2, 20, 5e-6)), 1e-6);
}

TEST(Determinism, ResortingAndSkinDoNotChangeTheTrajectory) {
  const ParticleStore reference = final_state(1, 0, 5e-6);
  EXPECT_LT(largest_difference(reference, final_state(1, 1, 5e-6)), 1e-6);
  EXPECT_LT(largest_difference(reference, final_state(1, 1, 2e-6)), 1e-6);
}

}  // namespace
}  // namespace spreadsim::dem
