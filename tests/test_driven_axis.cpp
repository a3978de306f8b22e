// A body driven along an axis by a feedforward voice coil, springs and a damper
// (dem/driven_axis.hpp, actuator/feedforward_drive.hpp): alone it settles at the actuator model's
// amplitude and phase, at the force limit at the model's reach, under a held drive by sin(x)/x;
// a steady load moves its rest point by load / stiffness; with a particle, momentum is conserved.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "actuator/feedforward_drive.hpp"
#include "actuator/sine_fit.hpp"
#include "core/binary_archive.hpp"
#include "core/error.hpp"
#include "dem/driven_axis.hpp"
#include "geometry/shapes.hpp"
#include "test_support.hpp"

namespace spreadsim {
namespace {

constexpr double pi = std::numbers::pi;

// The testbed's assumed moving mass and damping (scenarios/actuator/spring_sets.toml) on springs of
// `stiffness_n_m` (1.2 MN/m: natural frequency 390 Hz).
actuator::Oscillator roller(double stiffness_n_m) {
  return {0.2, stiffness_n_m, 40.0};
}

actuator::FeedforwardDrive drive_of(const actuator::Oscillator& o, double amplitude_m,
                                    double force_limit_n, double phase_rad = 0.0) {
  return {o, {477.0, amplitude_m, phase_rad, 0.0}, 0.01, 1.0, force_limit_n};
}

dem::DrivenAxis axis_of(const actuator::FeedforwardDrive& drive, double sample_period_s) {
  const actuator::Oscillator& o = drive.oscillator;
  return {
      {0, 1, 0}, o.moving_mass_kg, o.stiffness_n_m, o.damping_n_s_m,
      1.0,       drive.start_s,    sample_period_s, [drive](double t) { return drive.force_n(t); }};
}

// The displacement from t = 0 to `duration_s` at step dt under a steady load; the trace holds
// the last `fit_s` of it.
actuator::Trace run_axis(const dem::DrivenAxis& axis, double duration_s, double fit_s,
                         double load_n = 0.0, double dt = 1e-6) {
  dem::DrivenAxisState s;
  actuator::Trace trace;
  const auto steps = static_cast<long>(std::llround(duration_s / dt));
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    dem::open_axis_step(axis, s, t, dt, load_n);
    dem::close_axis_step(axis, s, t, dt, load_n);
    if (t + dt > duration_s - fit_s && k % 10 == 0) {
      trace.time_s.push_back(t + dt);
      trace.position_m.push_back(s.displacement_m);
    }
  }
  return trace;
}

TEST(DrivenAxis, FreeRollerSettlesAtTheTargetAmplitudeAndPhase) {
  const auto drive = drive_of(roller(1.2e6), 87e-6, 95.7, 0.3);
  ASSERT_LT(drive.force_amplitude_n(), 95.7);  // within the limit: the target itself
  // The transient decays with 2 m / b = 10 ms: after 0.3 s nothing of it is left.
  const auto fit = actuator::fit_sine(run_axis(axis_of(drive, 0.0), 0.3, 0.02));
  EXPECT_NEAR(fit.frequency_hz, 477.0, 0.01);
  EXPECT_NEAR(fit.amplitude_m, 87e-6, 87e-6 * 2e-4);
  EXPECT_NEAR(fit.offset_m, 0.0, 1e-9);
  // The fit's phase is at its trace's t = 0; the target's at the drive's start.
  const double expected = 0.3 - 2 * pi * 477.0 * drive.start_s;
  EXPECT_NEAR(std::remainder(fit.phase_rad - expected, 2 * pi), 0.0, 2e-3);
}

TEST(DrivenAxis, ForceLimitedRollerSettlesAtTheModelsReach) {
  const actuator::Oscillator no_springs = roller(0.0);
  const auto drive = drive_of(no_springs, 87e-6, 95.7);
  const double reach = actuator::reachable_amplitude_m(no_springs, 477.0, 95.7);
  ASSERT_LT(reach, 0.7 * 87e-6);  // 156 N would be needed
  EXPECT_DOUBLE_EQ(drive.commanded_amplitude_m(), reach);
  EXPECT_NEAR(drive.force_amplitude_n(), 95.7, 1e-9);
  // Without springs the mean position drifts with the start's velocity: fit the oscillation.
  const auto fit = actuator::fit_sine(run_axis(axis_of(drive, 0.0), 0.3, 0.02));
  EXPECT_NEAR(fit.amplitude_m, reach, reach * 2e-4);
}

TEST(DrivenAxis, HeldDriveLosesSinXOverXAndLagsHalfASample) {
  const auto drive = drive_of(roller(1.2e6), 87e-6, 95.7);
  const double period = 1.0 / 8000.0;  // the testbed's controller
  const double free = actuator::free_amplitude_m(drive, period);
  ASSERT_LT(free, 0.995 * 87e-6);  // a measurable loss: x = 0.187, 0.58 %
  const auto fit = actuator::fit_sine(run_axis(axis_of(drive, period), 0.3, 0.02));
  EXPECT_NEAR(fit.amplitude_m, free, 87e-6 * 5e-4);
  const double lag = 2 * pi * 477.0 * 0.5 * period;
  const double expected = -lag - 2 * pi * 477.0 * drive.start_s;
  EXPECT_NEAR(std::remainder(fit.phase_rad - expected, 2 * pi), 0.0, 0.01);
}

TEST(DrivenAxis, SteadyLoadMovesTheRestPointByLoadOverStiffness) {
  dem::DrivenAxis axis{{0, 1, 0}, 0.2, 1.2e6, 400.0, 80.0, 0.0, 0.0, [](double) { return 0.0; }};
  const auto trace = run_axis(axis, 0.05, 0.001, 3e-3);
  for (const double y : trace.position_m) EXPECT_NEAR(y, 80.0 * 3e-3 / 1.2e6, 1e-12);
}

TEST(DrivenAxis, RestsBeforeItsStart) {
  const auto drive = drive_of(roller(1.2e6), 87e-6, 95.7);
  const dem::DrivenAxis axis = axis_of(drive, 1.0 / 8000.0);
  dem::DrivenAxisState s;
  for (int k = 0; k < 9000; ++k) {
    dem::open_axis_step(axis, s, k * 1e-6, 1e-6, 1e-3);
    dem::close_axis_step(axis, s, k * 1e-6, 1e-6, 1e-3);
  }
  EXPECT_EQ(s.displacement_m, 0.0);
  EXPECT_EQ(s.velocity_m_s, 0.0);
  EXPECT_EQ(s.samples, 0);
}

// A particle thrown at a free plate (no springs, damper or drive) on a driven axis along the
// throw: the contact's forces are equal and opposite, so the two momenta sum to the particle's
// first one throughout, while the plate takes up speed.
TEST(DrivenAxis, ParticleAndFreePlateConserveMomentum) {
  dem::Material m;  // the study's law, adhesion included
  constexpr double radius = 15e-6;
  dem::ParticleStore p;
  p.add(1, {0.5e-3, 0.5e-3, radius + 2e-6}, radius, 4430.0, {0.0, 0.0, -0.05});
  const double particle_mass = p.mass[0];
  auto surface = std::make_shared<geometry::MeshIndex>(
      geometry::make_rectangle({0, 0, 0}, {1e-3, 0, 0}, {0, 1e-3, 0}), 4 * radius);
  const double plate_mass = 3.0 * particle_mass;
  dem::MeshWall plate{"plate", surface, {}, m.friction, 1.0};
  plate.driven =
      dem::DrivenAxis{{0, 0, 1}, plate_mass, 0.0, 0.0, 1.0, 0.0, 0.0, [](double) { return 0.0; }};
  dem::Simulation sim(test::box_settings(m, 1e-3, false), std::move(p), {}, {plate});
  const double before = particle_mass * -0.05;
  double plate_speed = 0.0;
  for (int k = 0; k < 60; ++k) {
    sim.run(50);
    plate_speed = sim.driven_states()[0].velocity_m_s;
    const double total = particle_mass * sim.particles().velocity[0].z + plate_mass * plate_speed;
    ASSERT_NEAR(total, before, std::abs(before) * 1e-9) << "after " << (k + 1) * 50 << " steps";
  }
  EXPECT_LT(plate_speed, -0.005);  // pushed along
  EXPECT_DOUBLE_EQ(sim.meshes()[0].motion.at(sim.time()).velocity.z, plate_speed);
}

// A plate on a driven axis under a particle that rests on it (gravity along the axis).
dem::Simulation resting_on_a_plate(bool driven) {
  dem::Material m;
  constexpr double radius = 15e-6;
  dem::ParticleStore p;
  p.add(1, {0.5e-3, 0.5e-3, radius}, radius, 4430.0, {});
  auto surface = std::make_shared<geometry::MeshIndex>(
      geometry::make_rectangle({0, 0, 0}, {1e-3, 0, 0}, {0, 1e-3, 0}), 4 * radius);
  dem::MeshWall plate{"plate", surface, {}, m.friction, 1.0};
  if (driven)
    plate.driven =
        dem::DrivenAxis{{0, 0, 1}, 1e-9, 10.0, 1e-7,
                        1.0,       0.0,  1e-5, [](double t) { return 1e-8 * std::sin(2e4 * t); }};
  return dem::Simulation(test::box_settings(m, 1e-3, false, {0, 0, -9.81}), std::move(p), {},
                         {plate});
}

std::string state_of(const dem::Simulation& sim) {
  std::ostringstream bytes(std::ios::binary);
  BinaryWriter writer(bytes);
  sim.save_state(writer);
  return bytes.str();
}

void restore(dem::Simulation& sim, const std::string& state) {
  std::istringstream in(state, std::ios::binary);
  BinaryReader reader(in, "state.bin");
  sim.restore_state(reader);
}

// The axis' state travels with the checkpoint: a restored run continues the same run.
TEST(DrivenAxis, RestoredStateContinuesTheSameRun) {
  dem::Simulation first = resting_on_a_plate(true);
  first.run(500);
  const std::string saved = state_of(first);
  first.run(500);
  dem::Simulation second = resting_on_a_plate(true);
  restore(second, saved);
  second.run(500);
  ASSERT_NE(first.driven_states()[0].displacement_m, 0.0);
  EXPECT_EQ(second.driven_states()[0].displacement_m, first.driven_states()[0].displacement_m);
  EXPECT_EQ(second.driven_states()[0].samples, first.driven_states()[0].samples);
  EXPECT_EQ(second.particles().position[0].z, first.particles().position[0].z);
  EXPECT_EQ(second.meshes()[0].motion.driven_offset.z, first.meshes()[0].motion.driven_offset.z);
}

// The state of `sim` (one particle, one body) in an older format: 4 is 5 without the drift frame,
// 3 holds one thread range in place of the rows' work, 2 is 3 without the driven axes' states.
std::string in_older_format(const dem::Simulation& sim, std::uint64_t format) {
  std::string state = state_of(sim);
  const std::size_t word = sizeof(std::uint64_t);
  const std::size_t axes = word + sizeof(dem::DrivenAxisState);
  const std::size_t loads = word + sizeof(dem::BodyLoad);
  const std::size_t boundaries = word + word + sizeof(dem::ContactHistory) + word + 1;
  const std::size_t row_costs = word + sizeof(double);
  const std::size_t frame = sizeof(Vec3) + sizeof(std::int64_t);
  const std::size_t frame_at = state.size() - axes - loads - boundaries - frame;
  state.erase(frame_at, frame);
  if (format <= 3) {
    std::ostringstream ranges(std::ios::binary);
    BinaryWriter writer(ranges);
    writer.array(std::vector<std::uint32_t>{0, 1});
    state.replace(frame_at - row_costs, row_costs, ranges.str());
  }
  if (format == 2) state.resize(state.size() - axes);
  state.replace(0, word, reinterpret_cast<const char*>(&format), word);
  return state;
}

// A state of format 3 (the thread ranges saved) or 4 (the rows' work, no drift frame) continues
// the run as one of format 5 does, where the frame was at rest.
void expect_state_of_format_continues_the_run(std::uint64_t format) {
  dem::Simulation first = resting_on_a_plate(true);
  first.run(500);
  const std::string saved = in_older_format(first, format);
  first.run(500);
  dem::Simulation second = resting_on_a_plate(true);
  restore(second, saved);
  second.run(500);
  EXPECT_EQ(second.driven_states()[0].displacement_m, first.driven_states()[0].displacement_m);
  EXPECT_EQ(second.particles().position[0].z, first.particles().position[0].z);
}

TEST(DrivenAxis, StateOfFormat3ContinuesTheRun) {
  expect_state_of_format_continues_the_run(3);
}

TEST(DrivenAxis, StateOfFormat4ContinuesTheRun) {
  expect_state_of_format_continues_the_run(4);
}

// A state of format 2 (before driven axes) restores where no axis has started, and is refused
// where one has.
TEST(DrivenAxis, StateWithoutAxesRestoresOnlyBeforeAnAxisStarts) {
  dem::Simulation plain = resting_on_a_plate(false);
  plain.run(300);
  const std::string state = in_older_format(plain, 2);
  dem::Simulation again = resting_on_a_plate(false);
  restore(again, state);
  again.run(300);
  plain.run(300);
  EXPECT_EQ(again.particles().position[0].z, plain.particles().position[0].z);
  dem::Simulation driven = resting_on_a_plate(true);
  try {
    restore(driven, state);
    FAIL() << "an axis that had started was put at rest";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("without the axis' state"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace spreadsim
