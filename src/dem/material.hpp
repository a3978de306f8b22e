#pragma once
// Material parameters as the user gives them, and the contact constants derived from them once
// per run (parameters apart from per-contact state).
#include <optional>
#include <string>

#include "dem/kernels/contact_parameters.hpp"
#include "dem/surface_energy_scatter.hpp"

namespace spreadsim::dem {

enum class RollingModel { coulomb, viscous, none };
const char* to_string(RollingModel model);
RollingModel rolling_model_from_string(const std::string& name);  // throws std::invalid_argument

enum class NormalModel { linear, hertz };
const char* to_string(NormalModel model);
NormalModel normal_model_from_string(const std::string& name);  // throws std::invalid_argument

enum class TangentialModel { linear, mindlin };
const char* to_string(TangentialModel model);
TangentialModel tangential_model_from_string(
    const std::string& name);  // throws std::invalid_argument

// Defaults: the reference study's table (data/reference/dem_parameters.csv), gamma = 0.64 mJ/m^2.
struct Material {
  NormalModel normal_model = NormalModel::linear;
  TangentialModel tangential_model = TangentialModel::linear;
  double density_kg_m3 = 4430.0;
  double youngs_modulus_pa = 0.0;  // the Hertz and Mindlin laws' E; unused by the linear ones
  double poisson_ratio = 0.342;
  double normal_stiffness_n_m = 0.34;
  double restitution = 0.4;
  double friction = 0.8;
  double rolling_friction = 0.07;
  RollingModel rolling_model = RollingModel::coulomb;
  // Speed below which viscous rolling resistance grows linearly with the rolling velocity.
  double rolling_reference_speed_m_s = 1e-3;
  double surface_energy_j_m2 = 0.64e-3;
  SurfaceEnergyScatter surface_energy_scatter;  // from particle to particle; none by default
  double hamaker_j = 40e-20;
  double adhesion_cutoff_relative = 0.01;  // g_cut = value * R*
  double adhesion_cutoff_m = 0.0;          // > 0: absolute cut-off instead of the relative one
  bool tension_cutoff = true;
};

// The adhesion cut-off g_cut = relative R* + absolute: an absolute cut-off replaces the relative
// one. Also what the neighbour search must reach (simulation.hpp: with_reach_of).
struct AdhesionCutoff {
  double relative, absolute;
};
AdhesionCutoff adhesion_cutoff(const Material& material);

// Particle-particle constants. Walls use `with_wall(friction, surface_energy_factor)`, or the
// constants of a pair of materials.
ContactParameters derive_contact_parameters(const Material& material);

// The values a scenario sets for one pair of materials; the others follow from the two.
struct PairValues {
  std::optional<double> normal_stiffness_n_m, restitution, friction, rolling_friction,
      surface_energy_j_m2;
};
// The constants of a contact between the powder and a body of another material: E* and G* of
// the two; where `pair` does not set them, k_n of the two springs in series, the smaller
// restitution, friction and rolling friction, and the geometric mean of the surface energies
// and Hamaker constants. The contact law (its models, the tension and adhesion cut-offs) is the
// powder's: one per run. A pair of one material gives derive_contact_parameters' constants.
ContactParameters derive_pair_parameters(const Material& powder, const Material& body,
                                         const PairValues& pair = {});
ContactParameters with_wall(ContactParameters particle, double wall_friction,
                            double surface_energy_factor);

// d_n = 2|ln e| sqrt(k_n m* / (ln^2 e + pi^2)) written as factor * sqrt(m*); e = 0 is critical.
double restitution_damping_factor(double restitution, double normal_stiffness);
// The c of the Hertz dashpot d_n = c sqrt(m* k_h) delta^(1/4), k_h = 4/3 E* sqrt(R*), for which a
// head-on impact rebounds with `restitution` (> 0) at any speed, with or without the tension
// cut-off: solved on the dimensionless impact, which no speed, mass or modulus changes.
double hertz_damping_coefficient(double restitution, bool tension_cutoff);
// Whether the material uses E (a Hertz normal or a Mindlin tangential law).
bool uses_youngs_modulus(const Material& material);

// The default time step for particles of mass down to `smallest_mass`: 0.75 * 0.22 *
// sqrt(m_min / k_n) for the linear law (the critical step with friction, with a safety margin);
// with a Hertz or Mindlin law also at most 0.2 of the Rayleigh time pi R sqrt(rho / G) /
// (0.1631 nu + 0.8766) of the smallest particle. `time_step_rule` says which, for messages.
double default_time_step(const Material& material, double smallest_mass);
std::string time_step_rule(const Material& material);
// "DT s exceeds the stable step S s (rule)" when `time_step` exceeds `stable`, else empty: the
// words of every check of a time step against its stable step.
std::string time_step_excess(const Material& material, double time_step, double stable);

}  // namespace spreadsim::dem
