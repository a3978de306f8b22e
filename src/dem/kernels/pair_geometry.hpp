#pragma once
// What a contact law needs to know about where two bodies meet, and how a pair of spheres gives
// it: plain values and stateless functions, the same on every backend.
#include <cmath>

#include "core/kernel.hpp"
#include "core/vec3.hpp"

namespace spreadsim::dem {

// What a law needs to know about one contact. Body j may be a wall (R_j infinite, w_j = 0).
struct ContactGeometry {
  Vec3 normal;                 // unit vector from the centre of i towards body j
  double gap;                  // surface separation; negative is overlap
  double effective_radius;     // R*
  double root_effective_mass;  // sqrt(m*), m* the effective mass
  double lever_i;              // distance from the centre of i to the contact point
  double lever_j;              // the same for j (unused for walls)
  // This contact's surface energy over the law's: sqrt(f_i f_j), or sqrt(f_i) on a wall; read
  // only by ScatteredDmtAdhesion.
  double surface_energy_factor = 1.0;
};

// R* = R_i R_j / (R_i + R_j) and sqrt(m*), m* = m_i m_j / (m_i + m_j): a pair's constants.
SPREADSIM_KERNEL double effective_radius(double radius_i, double radius_j) {
  return radius_i * radius_j / (radius_i + radius_j);
}
SPREADSIM_KERNEL double root_effective_mass(double mass_i, double mass_j) {
  return std::sqrt(mass_i * mass_j / (mass_i + mass_j));
}

// The geometry of two spheres whose centres are `d` apart (from i to j), of R* `r_star` and
// sqrt(m*) `root_m_star`: the contact point halfway into the overlap (or the gap), so each lever
// is its radius plus half the gap. A wall is a partner of radius zero at the particle's foot.
SPREADSIM_KERNEL ContactGeometry sphere_pair_geometry(const Vec3& d, double radius_i,
                                                      double radius_j, double r_star,
                                                      double root_m_star) {
  const double distance = std::sqrt(norm_squared(d));
  const double gap = distance - (radius_i + radius_j);
  return {(1.0 / distance) * d, gap, r_star, root_m_star, radius_i + 0.5 * gap,
          radius_j + 0.5 * gap};
}

}  // namespace spreadsim::dem
