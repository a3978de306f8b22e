// Same inputs give the same result: bit-identical for one thread count, equal within summation
// order across thread counts, and independent of when particles are re-sorted (which moves the
// contact history with its pair); a checkpoint continues the run, on every backend
// (backend_cases.hpp).
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <sstream>
#include <string>

#include "backend_cases.hpp"
#include "test_support.hpp"

namespace spreadsim::dem {
namespace {

constexpr double size = 0.5e-3;

template <typename Backend>
class Determinism : public ::testing::Test {
 protected:
  using Simulation = BasicSimulation<Backend>;

  void TearDown() override { omp_set_num_threads(omp_get_num_procs()); }

  // A cohesive pile settling on a floor: many sticking contacts with history.
  static Simulation pile(int resort_every = 20, double skin = 5e-6) {
    Material m;
    auto settings = test::box_settings(m, size, false, {0, 0, -9.81});
    settings.domain.periodic = {true, true, false};
    settings.neighbours.resort_every_builds = resort_every;
    settings.neighbours.skin = skin;
    const PlaneWall floor{{0, 0, 0}, {0, 0, 1}, {}, 0.8, 1.0};
    return Simulation(settings, test::random_gas(300, size, 5, 0.3), {floor});
  }

  // The pile after `steps` steps on `threads` threads, run in calls of `chunk` steps each (0: one
  // call), its particles in id order for comparison.
  static ParticleStore final_state(int threads, int resort_every, double skin, int steps = 1000,
                                   int chunk = 0) {
    omp_set_num_threads(threads);
    Simulation sim = pile(resort_every, skin);
    const int per_call = chunk > 0 ? chunk : steps;
    for (int done = 0; done < steps; done += per_call) sim.run(std::min(per_call, steps - done));
    EXPECT_GT(sim.counters().neighbour_builds, 3);
    return in_id_order(sim.particles());
  }

  static ParticleStore in_id_order(ParticleStore p) {
    std::vector<std::uint32_t> order(p.size());
    for (std::uint32_t k = 0; k < order.size(); ++k) order[p.id[k] - 1] = k;
    p.permute(order);
    return p;
  }

  static std::string state_of(const Simulation& sim) {
    std::ostringstream bytes(std::ios::binary);
    BinaryWriter writer(bytes);
    sim.save_state(writer);
    return bytes.str();
  }

  static void restore(Simulation& sim, const std::string& state) {
    std::istringstream bytes(state, std::ios::binary);
    BinaryReader reader(bytes, "state");
    sim.restore_state(reader);
  }
};
TYPED_TEST_SUITE(Determinism, test::Backends, test::BackendNames);

double largest_difference(const ParticleStore& a, const ParticleStore& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max({worst, norm(a.position[i] - b.position[i]) / 1e-6,
                      norm(a.velocity[i] - b.velocity[i]) / 1e-3});
  return worst;
}

TYPED_TEST(Determinism, SameThreadCountIsBitIdentical) {
  const ParticleStore a = TestFixture::final_state(2, 20, 5e-6);
  const ParticleStore b = TestFixture::final_state(2, 20, 5e-6);
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.position[i], b.position[i]);
    ASSERT_EQ(a.angular_velocity[i], b.angular_velocity[i]);
  }
}

// Within a run, a step's closing half kick is done in the pass that opens the next step; a run
// of many steps must still be its steps one after the other, bit for bit.
TYPED_TEST(Determinism, ARunInOneCallIsItsStepsOneAtATime) {
  const ParticleStore whole = TestFixture::final_state(2, 20, 5e-6);
  test::expect_same_particles(whole, TestFixture::final_state(2, 20, 5e-6, 1000, 1));
  test::expect_same_particles(whole, TestFixture::final_state(2, 20, 5e-6, 1000, 7));
}

TYPED_TEST(Determinism, OneAndTwoThreadsAgree) {
  EXPECT_LT(largest_difference(TestFixture::final_state(1, 20, 5e-6),
                               TestFixture::final_state(2, 20, 5e-6)),
            1e-6);
}

TYPED_TEST(Determinism, ResortingAndSkinDoNotChangeTheTrajectory) {
  const ParticleStore reference = TestFixture::final_state(1, 0, 5e-6);
  EXPECT_LT(largest_difference(reference, TestFixture::final_state(1, 1, 5e-6)), 1e-6);
  EXPECT_LT(largest_difference(reference, TestFixture::final_state(1, 1, 2e-6)), 1e-6);
}

// Restored on as many threads, a checkpoint continues the run bit for bit, with the rebuilds
// and the re-sorts of the pile between it and the end.
TYPED_TEST(Determinism, ACheckpointContinuesTheRunBitForBit) {
  omp_set_num_threads(2);
  auto straight = TestFixture::pile();
  straight.run(400);
  const std::string state = TestFixture::state_of(straight);
  const auto builds = straight.counters().neighbour_builds;
  straight.run(600);
  ASSERT_GT(straight.counters().neighbour_builds, builds + 2);
  auto resumed = TestFixture::pile();
  TestFixture::restore(resumed, state);
  resumed.run(600);
  test::expect_same_particles(straight.particles(), resumed.particles());
  EXPECT_EQ(TestFixture::state_of(straight), TestFixture::state_of(resumed));
}

// A checkpoint holds nothing of the thread count: restored on two threads, one made on one saves
// the same bytes again, and the run goes on as close to the one-thread run as two threads keep
// any run.
TYPED_TEST(Determinism, ACheckpointHoldsNothingOfTheThreadCount) {
  omp_set_num_threads(1);
  auto one_thread = TestFixture::pile();
  one_thread.run(400);
  const std::string state = TestFixture::state_of(one_thread);
  omp_set_num_threads(2);
  auto two_threads = TestFixture::pile();
  TestFixture::restore(two_threads, state);
  EXPECT_EQ(TestFixture::state_of(two_threads), state);
  two_threads.run(600);
  omp_set_num_threads(1);
  one_thread.run(600);
  EXPECT_LT(largest_difference(TestFixture::in_id_order(one_thread.particles()),
                               TestFixture::in_id_order(two_threads.particles())),
            1e-6);
}

}  // namespace
}  // namespace spreadsim::dem
