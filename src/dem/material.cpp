#include "dem/material.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace spreadsim::dem {

const char* to_string(RollingModel model) {
  switch (model) {
    case RollingModel::coulomb: return "coulomb";
    case RollingModel::viscous: return "viscous";
    case RollingModel::none: return "none";
  }
  return "?";
}

RollingModel rolling_model_from_string(const std::string& name) {
  if (name == "coulomb") return RollingModel::coulomb;
  if (name == "viscous") return RollingModel::viscous;
  if (name == "none") return RollingModel::none;
  throw std::invalid_argument("unknown rolling model '" + name + "'");
}

double restitution_damping_factor(double restitution, double normal_stiffness) {
  if (restitution <= 0.0) return 2.0 * std::sqrt(normal_stiffness);
  const double log_e = std::log(restitution);
  return 2.0 * std::abs(log_e) *
         std::sqrt(normal_stiffness / (log_e * log_e + std::numbers::pi * std::numbers::pi));
}

double default_time_step(double smallest_mass, double normal_stiffness) {
  return 0.75 * 0.22 * std::sqrt(smallest_mass / normal_stiffness);
}

ContactParameters derive_contact_parameters(const Material& m) {
  // Tangential-to-normal stiffness ratio of Hertz-Mindlin theory for equal materials.
  const double kappa = (1.0 - m.poisson_ratio) / (1.0 - 0.5 * m.poisson_ratio);
  ContactParameters p;
  p.normal_stiffness = m.normal_stiffness_n_m;
  p.tangential_stiffness = kappa * m.normal_stiffness_n_m;
  p.rolling_stiffness = kappa * m.normal_stiffness_n_m;
  p.damping_factor = restitution_damping_factor(m.restitution, m.normal_stiffness_n_m);
  p.friction = m.friction;
  p.rolling_friction = m.rolling_friction;
  p.rolling_reference_speed = m.rolling_reference_speed_m_s;
  p.surface_energy = m.surface_energy_j_m2;
  p.hamaker = m.hamaker_j;
  p.saturation_gap = m.surface_energy_j_m2 > 0.0
                         ? std::sqrt(m.hamaker_j / (24.0 * std::numbers::pi * m.surface_energy_j_m2))
                         : 0.0;
  p.cutoff_relative = m.adhesion_cutoff_m > 0.0 ? 0.0 : m.adhesion_cutoff_relative;
  p.cutoff_absolute = m.adhesion_cutoff_m;
  return p;
}

ContactParameters with_wall(ContactParameters p, double wall_friction,
                            double surface_energy_factor) {
  p.friction = wall_friction;
  p.surface_energy *= surface_energy_factor;
  p.saturation_gap =
      p.surface_energy > 0.0 ? std::sqrt(p.hamaker / (24.0 * std::numbers::pi * p.surface_energy))
                             : 0.0;
  return p;
}

}  // namespace spreadsim::dem
