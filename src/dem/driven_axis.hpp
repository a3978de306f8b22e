#pragma once
// A body that its laws do not move alone: along one direction it follows Newton's second law, a
// mass on springs and a damper pushed by a drive and by the particles' load. The drive is a force
// that a controller commands at its samples and holds in between (the voice-coil-driven roller of
// the reference study's testbed; actuator/feedforward_drive.hpp gives the force). The body's laws
// still move it as before; the axis adds its displacement along `direction` (BodyMotion's
// driven_offset).
#include <cstdint>
#include <functional>

#include "core/vec3.hpp"
#include "motion/motion_law.hpp"

namespace spreadsim::dem {

struct DrivenAxis {
  Vec3 direction{0.0, 1.0, 0.0};  // unit
  double mass_kg = 0.0;
  double stiffness_n_m = 0.0;
  double damping_n_s_m = 0.0;
  // The particles' load along the axis, times this, acts on it: a body longer than the periodic
  // width that is simulated carries the load of its whole length.
  double load_scale = 1.0;
  // The drive commands drive(t) at t = start_s + k sample_period_s and holds it to the next
  // sample (0: at every step). Before start_s the axis is held at rest.
  double start_s = 0.0;
  double sample_period_s = 0.0;
  std::function<double(double)> drive;
};

// Where the axis stands; saved with the simulation's state.
struct DrivenAxisState {
  double displacement_m = 0.0;
  double velocity_m_s = 0.0;
  double drive_force_n = 0.0;  // commanded at the last sample
  std::int64_t samples = 0;    // taken so far
};

// Velocity Verlet, as for the particles, over the step from time_s to time_s + dt. The first half
// with the load of time_s: half kick, drift. The second, once the load of time_s + dt is known:
// the closing half kick. Nothing moves in a step that begins before the axis' start.
void open_axis_step(const DrivenAxis& axis, DrivenAxisState& state, double time_s, double dt,
                    double load_n);
void close_axis_step(const DrivenAxis& axis, DrivenAxisState& state, double time_s, double dt,
                     double load_n);

// Puts the body's motion where the axis' state says (driven_offset and driven_velocity).
void place_on_axis(motion::BodyMotion& motion, const DrivenAxis& axis,
                   const DrivenAxisState& state);

}  // namespace spreadsim::dem
