#include "dem/driven_axis.hpp"

namespace spreadsim::dem {
namespace {

// The drive's force at time_s: the samples up to it taken, the last one held.
double drive_force(const DrivenAxis& axis, DrivenAxisState& s, double time_s) {
  if (axis.sample_period_s <= 0.0) return s.drive_force_n = axis.drive(time_s);
  for (double next = axis.start_s + static_cast<double>(s.samples) * axis.sample_period_s;
       next <= time_s;
       next = axis.start_s + static_cast<double>(s.samples) * axis.sample_period_s) {
    s.drive_force_n = axis.drive(next);
    ++s.samples;
  }
  return s.drive_force_n;
}

double acceleration(const DrivenAxis& axis, DrivenAxisState& s, double time_s, double load_n) {
  const double force = drive_force(axis, s, time_s) - axis.stiffness_n_m * s.displacement_m -
                       axis.damping_n_s_m * s.velocity_m_s + axis.load_scale * load_n;
  return force / axis.mass_kg;
}

}  // namespace

void open_axis_step(const DrivenAxis& axis, DrivenAxisState& s, double time_s, double dt,
                    double load_n) {
  if (time_s < axis.start_s) return;
  s.velocity_m_s += 0.5 * dt * acceleration(axis, s, time_s, load_n);
  s.displacement_m += dt * s.velocity_m_s;
}

// The damper reads the half-step velocity, as the particles' contacts do.
void close_axis_step(const DrivenAxis& axis, DrivenAxisState& s, double time_s, double dt,
                     double load_n) {
  if (time_s < axis.start_s) return;
  s.velocity_m_s += 0.5 * dt * acceleration(axis, s, time_s + dt, load_n);
}

void place_on_axis(motion::BodyMotion& motion, const DrivenAxis& axis,
                   const DrivenAxisState& state) {
  motion.driven_offset = state.displacement_m * axis.direction;
  motion.driven_velocity = state.velocity_m_s * axis.direction;
}

}  // namespace spreadsim::dem
