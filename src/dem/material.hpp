#pragma once
// Material parameters as the user gives them, and the contact constants derived from them once
// per run (parameters apart from per-contact state).
#include <string>

#include "dem/kernels/contact_parameters.hpp"

namespace spreadsim::dem {

enum class RollingModel { coulomb, viscous, none };
const char* to_string(RollingModel model);
RollingModel rolling_model_from_string(const std::string& name);  // throws std::invalid_argument

// Defaults: the reference study's table (data/reference/dem_parameters.csv), gamma = 0.64 mJ/m^2.
struct Material {
  double density_kg_m3 = 4430.0;
  double poisson_ratio = 0.342;
  double normal_stiffness_n_m = 0.34;
  double restitution = 0.4;
  double friction = 0.8;
  double rolling_friction = 0.07;
  RollingModel rolling_model = RollingModel::coulomb;
  // Speed below which viscous rolling resistance grows linearly with the rolling velocity.
  double rolling_reference_speed_m_s = 1e-3;
  double surface_energy_j_m2 = 0.64e-3;
  double hamaker_j = 40e-20;
  double adhesion_cutoff_relative = 0.01;  // g_cut = value * R*
  double adhesion_cutoff_m = 0.0;          // > 0: absolute cut-off instead of the relative one
  bool tension_cutoff = true;
};

// Particle-particle constants. Walls use `with_wall(friction, surface_energy_factor)`.
ContactParameters derive_contact_parameters(const Material& material);
ContactParameters with_wall(ContactParameters particle, double wall_friction,
                            double surface_energy_factor);

// d_n = 2|ln e| sqrt(k_n m* / (ln^2 e + pi^2)) written as factor * sqrt(m*); e = 0 is critical.
double restitution_damping_factor(double restitution, double normal_stiffness);
// 0.75 * 0.22 * sqrt(m_min / k_n): the critical step with friction, with a safety margin.
double default_time_step(double smallest_mass, double normal_stiffness);

}  // namespace spreadsim::dem
