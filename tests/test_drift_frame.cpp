// The drift frame (dem/drift_frame.hpp): the neighbour list, the close-pair sets and the
// boundaries' candidates measure each particle's drift relative to most of the powder when it
// moves together, and that changes how often they are made, not which contacts the run has.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <sstream>

#include "dem/drift_frame.hpp"
#include "test_support.hpp"

namespace spreadsim::dem {
namespace {

constexpr std::array<bool, 3> kOpen{false, false, false};

std::vector<Vec3> velocities(std::size_t count, const Vec3& v) {
  return std::vector<Vec3>(count, v);
}

TEST(DriftFrame, FollowsMostOfThePowderWhenItMovesTogether) {
  constexpr double dt = 1e-7;
  std::vector<Vec3> lifted = velocities(1000, {0.0, 0.0, 0.3});
  for (int k = 0; k < 10; ++k) lifted.push_back({});  // stuck on a wall
  const Vec3 drift = common_drift_per_step(lifted, kOpen, dt);
  EXPECT_DOUBLE_EQ(drift.z, 0.3 * dt);
  EXPECT_EQ(drift.x, 0.0);
  EXPECT_EQ(drift.y, 0.0);
}

// Along a periodic axis it stays at rest, so that positions leave the box by half a skin at most
// (they are wrapped into it at builds).
TEST(DriftFrame, StaysAtRestAlongPeriodicAxes) {
  constexpr double dt = 1e-7;
  const Vec3 drift =
      common_drift_per_step(velocities(100, {0.3, 0.2, 0.1}), {true, false, true}, dt);
  EXPECT_EQ(drift.x, 0.0);
  EXPECT_DOUBLE_EQ(drift.y, 0.2 * dt);
  EXPECT_EQ(drift.z, 0.0);
}

TEST(DriftFrame, StaysAtRestWhereThePowderDoesNotMoveTogether) {
  constexpr double dt = 1e-7;
  // A still bed crossed by a few fast particles: most of it is at rest already.
  std::vector<Vec3> bed = velocities(1000, {1e-6, 0.0, -1e-6});
  for (int k = 0; k < 10; ++k) bed.push_back({0.5, 0.0, 0.2});
  EXPECT_EQ(common_drift_per_step(bed, kOpen, dt), Vec3{});
  // Two streams apart: relative to the larger the other moves twice as fast as at rest.
  std::vector<Vec3> streams = velocities(600, {0.0, 0.0, 0.3});
  for (int k = 0; k < 400; ++k) streams.push_back({0.0, 0.0, -0.3});
  EXPECT_EQ(common_drift_per_step(streams, kOpen, dt), Vec3{});
  EXPECT_EQ(common_drift_per_step({}, kOpen, dt), Vec3{});
}

// A cohesive block of touching particles standing on a floor that rises at 0.2 m/s under gravity,
// with a few particles at rest above it that the block runs into and then presses against a
// ceiling, as a piston lifts a powder into a tool.
struct Lift {
  ParticleStore particles;
  std::size_t touching_pairs = 0, floor_contacts = 0, ceiling_contacts = 0;
  std::int64_t builds = 0, close_pair_refreshes = 0, refreshes_near_moved = 0;
};

constexpr double kRadius = 15e-6, kLiftSpeed = 0.2;
constexpr std::int64_t kLiftSteps = 1800;          // of 0.1 us: the block rises 36 um
constexpr double kCeiling = 15 * kRadius + 10e-6;  // 10 um above the particles at rest

ParticleStore lifted_block(bool into_a_tool) {
  ParticleStore p;
  std::int64_t id = 1;
  const double pitch = 2.0 * kRadius;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 6; ++k) {
        // A slight, fixed jitter of the velocities, so that the block is not a rigid body.
        const double jitter = 1e-3 * (((i * 7 + j * 3 + k * 5) % 11) / 5.0 - 1.0);
        p.add(id++, {(i + 0.5) * pitch, (j + 0.5) * pitch, kRadius + k * pitch}, kRadius, 4430.0,
              {jitter, -jitter, kLiftSpeed + jitter});
      }
  for (int i = 0; i < 4 && into_a_tool; ++i)  // at rest above the block, in its way
    p.add(id++, {(2 * i + 1) * pitch, 4.2 * pitch, 6 * pitch + 2.0 * kRadius}, kRadius, 4430.0, {});
  return p;
}

Simulation lifting(bool drift_frame, bool into_a_tool) {
  const double size = 16 * kRadius;
  SimulationSettings s = test::box_settings(Material{}, size, true, {0.0, 0.0, -9.81});
  s.domain.periodic = {true, true, false};
  s.domain.max.z = 1e-3;
  s.time_step = 1e-7;
  s.drift_frame = drift_frame;
  const PlaneWall floor{{0, 0, 0}, {0, 0, 1}, {0, 0, kLiftSpeed}, 0.8, 1.0};
  // Without the particles at rest the block itself reaches the ceiling, in the last sixth.
  const double ceiling_height = into_a_tool ? kCeiling : 12 * kRadius + 30e-6;
  const PlaneWall ceiling{{0, 0, ceiling_height}, {0, 0, -1}, {}, 0.8, 1.0};
  return Simulation(s, lifted_block(into_a_tool), {floor, ceiling});
}

Lift lift(bool drift_frame, bool into_a_tool) {
  Simulation sim = lifting(drift_frame, into_a_tool);
  sim.run(kLiftSteps);
  return {sim.particles(),
          sim.touching_pairs(),
          sim.world().touching(0),
          sim.world().touching(1),
          sim.counters().neighbour_builds,
          sim.close_pair_refreshes(),
          sim.close_pair_refreshes_near_moved()};
}

// The particles' indices in the order of their ids.
std::vector<std::size_t> by_id(const ParticleStore& p) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  return order;
}

// Lists built at other steps sum the forces in another order (and re-sort the particles at
// other builds): the same run to rounding, particle by particle.
void expect_the_same_run(const Lift& with, const Lift& without) {
  EXPECT_EQ(with.touching_pairs, without.touching_pairs);
  EXPECT_EQ(with.floor_contacts, without.floor_contacts);
  EXPECT_EQ(with.ceiling_contacts, without.ceiling_contacts);
  ASSERT_EQ(with.particles.size(), without.particles.size());
  const std::vector<std::size_t> at = by_id(with.particles), other = by_id(without.particles);
  for (std::size_t k = 0; k < at.size(); ++k) {
    const std::size_t i = at[k], j = other[k];
    EXPECT_NEAR(norm(with.particles.position[i] - without.particles.position[j]), 0.0, 1e-12)
        << "particle " << with.particles.id[i];
    EXPECT_NEAR(norm(with.particles.velocity[i] - without.particles.velocity[j]), 0.0, 1e-8)
        << "particle " << with.particles.id[i];
  }
}

// Measured at rest, every particle soon leaves half the skin of where it was built; in the frame
// the list stands while the block rises, and the ceiling ahead finds the particles it carries.
TEST(DriftFrame, ALiftedPowderKeepsItsList) {
  const Lift with = lift(true, false), without = lift(false, false);
  ASSERT_GT(with.ceiling_contacts, 0u);
  expect_the_same_run(with, without);
  EXPECT_LT(4 * with.builds, without.builds);
}

// The particles above meet the block and then the ceiling: new pairs and wall contacts, found in
// the frame as at rest. The particles falling onto the block leave half the skin in either
// frame, but in the block's the close pairs are made again near the few that move in it.
TEST(DriftFrame, PairsAndWallsAheadOfALiftedPowderAreFound) {
  const Lift with = lift(true, true), without = lift(false, true);
  ASSERT_GT(with.ceiling_contacts, 0u);
  expect_the_same_run(with, without);
  EXPECT_LE(with.builds, without.builds);
  EXPECT_LT(4 * with.close_pair_refreshes, without.close_pair_refreshes);
  EXPECT_GT(with.refreshes_near_moved, with.close_pair_refreshes);
}

// The frame is part of the state: a restart in the middle of a lift continues it bit for bit.
TEST(DriftFrame, ACheckpointContinuesTheLiftBitForBit) {
  Simulation first = lifting(true, true);
  first.run(1500);
  std::stringstream state(std::ios::in | std::ios::out | std::ios::binary);
  BinaryWriter out(state);
  first.save_state(out);
  first.run(1500);
  Simulation second = lifting(true, true);
  BinaryReader in(state, "state");
  second.restore_state(in);
  second.run(1500);
  test::expect_same_particles(second.particles(), first.particles());
}

}  // namespace
}  // namespace spreadsim::dem
