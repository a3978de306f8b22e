#pragma once
// The constants of one kind of contact, derived from the material once per run (dem/material.hpp):
// plain values, the same on every backend.
#include "core/kernel.hpp"

namespace spreadsim::dem {

// Constants of one kind of contact (particle-particle, or particle and one wall).
struct ContactParameters {
  double normal_stiffness = 0.0;      // k_n [N/m] of the linear law
  double tangential_stiffness = 0.0;  // k_t = kappa k_n of the linear tangential spring
  double hertz_modulus = 0.0;         // 4/3 E* [Pa]: Hertz F_n = 4/3 E* a delta, a = sqrt(R* delta)
  double mindlin_modulus = 0.0;       // 8 G* [Pa]: Mindlin k_t = 8 G* a
  double damping_factor = 0.0;        // d_n = damping_factor sqrt(m*) (Hertz: times sqrt(a))
  double tangential_damping_ratio = 1.0;  // d_t / d_n of the Hertz damping
  double friction = 0.0;                  // mu
  double rolling_friction = 0.0;          // mu_r
  double rolling_reference_speed = 1e-3;
  double surface_energy = 0.0;   // gamma [J/m^2]
  double hamaker = 0.0;          // A [J]
  double saturation_gap = 0.0;   // g0 = sqrt(A / (24 pi gamma))
  double cutoff_relative = 0.0;  // g_cut = cutoff_relative * R* + cutoff_absolute
  double cutoff_absolute = 0.0;
  bool tension_cutoff = true;  // the normal contact force is never attractive

  SPREADSIM_KERNEL double adhesion_cutoff(double effective_radius) const {
    return cutoff_relative * effective_radius + cutoff_absolute;
  }
};

}  // namespace spreadsim::dem
