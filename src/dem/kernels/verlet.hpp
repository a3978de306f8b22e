#pragma once
// Velocity Verlet for one particle: the half kicks and the drift as stateless functions of plain
// values, the same on every backend (the CPU backend threads them in CpuForceLoop::kick_and_drift).
#include "core/kernel.hpp"
#include "core/vec3.hpp"

namespace spreadsim::dem {

// `times` half kicks in a row by the same force and torque, as that many separate kicks would
// (the same sums): v += (dt / 2) (F / m + g), w += (dt / 2) T / I.
SPREADSIM_KERNEL void half_kicks(Vec3& velocity, Vec3& angular_velocity, const Vec3& force,
                                 const Vec3& torque, double inverse_mass, double inverse_inertia,
                                 const Vec3& gravity, double half_step, int times) {
  const Vec3 acceleration = inverse_mass * force + gravity;
  const double angular_step = half_step * inverse_inertia;
  for (int k = 0; k < times; ++k) {
    velocity += half_step * acceleration;
    angular_velocity += angular_step * torque;
  }
}

SPREADSIM_KERNEL Vec3 drifted(const Vec3& position, const Vec3& velocity, double dt) {
  return position + dt * velocity;
}

}  // namespace spreadsim::dem
