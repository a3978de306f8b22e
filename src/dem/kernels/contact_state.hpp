#pragma once
// What every role of a contact law may read about one contact, worked out once per contact from
// its geometry and the bodies' motion: plain values, the same on every backend.
#include <algorithm>
#include <cmath>

#include "core/kernel.hpp"
#include "core/vec3.hpp"
#include "dem/kernels/pair_geometry.hpp"

namespace spreadsim::dem {

struct ContactMotion {
  Vec3 velocity_i, velocity_j;  // centre velocities (j: the wall's surface velocity)
  Vec3 angular_velocity_i, angular_velocity_j;
};

// The relative velocities and the contact radius are computed where a role asks for them (after
// inlining, only where a law uses them).
struct ContactState {
  Vec3 normal;                 // unit vector from the centre of i towards body j
  double gap;                  // surface separation; negative is overlap
  double overlap;              // -gap
  double effective_radius;     // R*
  double root_effective_mass;  // sqrt(m*)
  Vec3 contact_velocity;       // v_c: velocity of i's surface relative to j's at the contact point
  double approach_speed;       // v_n = v_c . n, positive when approaching
  Vec3 spin_difference;        // w_i - w_j
  double dt;                   // the time step, for the history springs
  double surface_energy_factor;  // ContactGeometry's

  // a = sqrt(R* overlap) of Hertz theory; zero when apart.
  SPREADSIM_KERNEL double contact_radius() const {
    return std::sqrt(effective_radius * std::max(overlap, 0.0));
  }
  SPREADSIM_KERNEL Vec3 tangential_velocity() const {  // v_t = v_c - v_n n
    return contact_velocity - approach_speed * normal;
  }
  SPREADSIM_KERNEL Vec3 rolling_velocity() const {  // v_r = R* n x (w_i - w_j)
    return effective_radius * cross(normal, spin_difference);
  }
};

// The state of a contact: the relative velocity is taken at the contact point, each body's spin
// acting over its lever.
SPREADSIM_KERNEL ContactState contact_state(const ContactGeometry& g, const ContactMotion& m,
                                            double dt) {
  const Vec3& n = g.normal;
  const Vec3 contact_velocity = m.velocity_i - m.velocity_j +
                                cross(m.angular_velocity_i, g.lever_i * n) +
                                cross(m.angular_velocity_j, g.lever_j * n);
  return {n,
          g.gap,
          -g.gap,
          g.effective_radius,
          g.root_effective_mass,
          contact_velocity,
          dot(contact_velocity, n),
          m.angular_velocity_i - m.angular_velocity_j,
          dt,
          g.surface_energy_factor};
}

}  // namespace spreadsim::dem
