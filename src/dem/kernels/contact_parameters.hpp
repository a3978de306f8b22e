#pragma once
// The constants of one kind of contact, derived from the material once per run (dem/material.hpp):
// plain values, the same on every backend.
#include "core/kernel.hpp"

namespace spreadsim::dem {

// Constants of one kind of contact (particle-particle, or particle and one wall).
struct ContactParameters {
  double normal_stiffness = 0.0;      // k_n [N/m]
  double tangential_stiffness = 0.0;  // k_t = kappa k_n
  double rolling_stiffness = 0.0;     // k_r = kappa k_n
  double damping_factor = 0.0;        // d_n = damping_factor * sqrt(m*)
  double friction = 0.0;              // mu
  double rolling_friction = 0.0;      // mu_r
  double rolling_reference_speed = 1e-3;
  double surface_energy = 0.0;   // gamma [J/m^2]
  double hamaker = 0.0;          // A [J]
  double saturation_gap = 0.0;   // g0 = sqrt(A / (24 pi gamma))
  double cutoff_relative = 0.0;  // g_cut = cutoff_relative * R* + cutoff_absolute
  double cutoff_absolute = 0.0;

  SPREADSIM_KERNEL double adhesion_cutoff(double effective_radius) const {
    return cutoff_relative * effective_radius + cutoff_absolute;
  }
};

}  // namespace spreadsim::dem
