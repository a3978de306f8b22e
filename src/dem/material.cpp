#include "dem/material.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "core/format.hpp"

namespace spreadsim::dem {

const char* to_string(RollingModel model) {
  switch (model) {
    case RollingModel::coulomb:
      return "coulomb";
    case RollingModel::viscous:
      return "viscous";
    case RollingModel::none:
      return "none";
  }
  return "?";
}

RollingModel rolling_model_from_string(const std::string& name) {
  if (name == "coulomb") return RollingModel::coulomb;
  if (name == "viscous") return RollingModel::viscous;
  if (name == "none") return RollingModel::none;
  throw std::invalid_argument("unknown rolling model '" + name + "'");
}

const char* to_string(NormalModel model) {
  return model == NormalModel::hertz ? "hertz" : "linear";
}

NormalModel normal_model_from_string(const std::string& name) {
  if (name == "linear") return NormalModel::linear;
  if (name == "hertz") return NormalModel::hertz;
  throw std::invalid_argument("unknown normal model '" + name + "'");
}

const char* to_string(TangentialModel model) {
  return model == TangentialModel::mindlin ? "mindlin" : "linear";
}

TangentialModel tangential_model_from_string(const std::string& name) {
  if (name == "linear") return TangentialModel::linear;
  if (name == "mindlin") return TangentialModel::mindlin;
  throw std::invalid_argument("unknown tangential model '" + name + "'");
}

double restitution_damping_factor(double restitution, double normal_stiffness) {
  if (restitution <= 0.0) return 2.0 * std::sqrt(normal_stiffness);
  const double log_e = std::log(restitution);
  return 2.0 * std::abs(log_e) *
         std::sqrt(normal_stiffness / (log_e * log_e + std::numbers::pi * std::numbers::pi));
}

namespace {

// The rebound speed of the dimensionless Hertz impact x'' = -F, F = x^(3/2) + c x^(1/4) x'
// (cut off at zero with the tension cut-off), x(0) = 0, x'(0) = 1, by fourth-order Runge-Kutta;
// zero if it has not left after many contact times (a strongly damped contact without the
// cut-off can stay).
double dimensionless_hertz_rebound(double c, bool tension_cutoff) {
  const auto acceleration = [&](double x, double v) {
    const double depth = std::max(x, 0.0);
    const double f = depth * std::sqrt(depth) + c * std::sqrt(std::sqrt(depth)) * v;
    return tension_cutoff ? -std::max(f, 0.0) : -f;
  };
  constexpr double h = 2e-4;
  double x = 0.0, v = 1.0;
  for (int step = 0; step < 1'000'000; ++step) {
    const double k1x = v, k1v = acceleration(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acceleration(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acceleration(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acceleration(x + h * k3x, v + h * k3v);
    const double x_next = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    const double v_next = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    if (x_next <= 0.0 && step > 0) return -(v + (v_next - v) * x / (x - x_next));
    x = x_next;
    v = v_next;
  }
  return 0.0;
}

double shear_modulus(const Material& m) {
  return m.youngs_modulus_pa / (2.0 * (1.0 + m.poisson_ratio));
}

double rayleigh_time(const Material& m, double radius) {
  return std::numbers::pi * radius * std::sqrt(m.density_kg_m3 / shear_modulus(m)) /
         (0.1631 * m.poisson_ratio + 0.8766);
}

bool uses_linear_stiffness(const Material& m) {
  return m.normal_model == NormalModel::linear || m.tangential_model == TangentialModel::linear;
}

}  // namespace

double hertz_damping_coefficient(double restitution, bool tension_cutoff) {
  if (!(restitution > 0.0 && restitution <= 1.0))
    throw std::invalid_argument("the Hertz damping needs a restitution in (0, 1]");
  if (restitution == 1.0) return 0.0;
  double low = 0.0, high = 1.0;
  while (dimensionless_hertz_rebound(high, tension_cutoff) > restitution && high < 1e6) high *= 2.0;
  for (int k = 0; k < 60 && high - low > 1e-12 * high; ++k) {
    const double mid = 0.5 * (low + high);
    (dimensionless_hertz_rebound(mid, tension_cutoff) > restitution ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

bool uses_youngs_modulus(const Material& m) {
  return m.normal_model == NormalModel::hertz || m.tangential_model == TangentialModel::mindlin;
}

double default_time_step(const Material& m, double smallest_mass) {
  double step = std::numeric_limits<double>::infinity();
  if (uses_linear_stiffness(m))
    step = 0.75 * 0.22 * std::sqrt(smallest_mass / m.normal_stiffness_n_m);
  if (uses_youngs_modulus(m)) {
    const double radius =
        std::cbrt(3.0 * smallest_mass / (4.0 * std::numbers::pi * m.density_kg_m3));
    step = std::min(step, 0.2 * rayleigh_time(m, radius));
  }
  return step;
}

std::string time_step_rule(const Material& m) {
  const std::string linear = "0.75 * 0.22 * sqrt(m_min / k_n)";
  const std::string rayleigh = "0.2 of the Rayleigh time of the smallest particle";
  if (!uses_youngs_modulus(m)) return linear;
  return uses_linear_stiffness(m) ? "the smaller of " + linear + " and " + rayleigh : rayleigh;
}

namespace {

// The elastic constants of a contact between two bodies: 1/E* = (1 - nu_a^2)/E_a +
// (1 - nu_b^2)/E_b and 1/G* = (2 - nu_a)/G_a + (2 - nu_b)/G_b (Johnson 1985; Mindlin 1949).
struct ReducedModuli {
  double normal, shear;
};
// Zero where the law uses no modulus.
ReducedModuli reduced_moduli(const Material& a, const Material& b) {
  if (!uses_youngs_modulus(a)) return {};
  const auto compliance = [](const Material& m) {
    return ReducedModuli{(1.0 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus_pa,
                         (2.0 - m.poisson_ratio) / shear_modulus(m)};
  };
  const ReducedModuli ca = compliance(a), cb = compliance(b);
  return {1.0 / (ca.normal + cb.normal), 1.0 / (ca.shear + cb.shear)};
}

// The constants of a contact of material `m` (the contact's own values: its restitution,
// friction, surface energy, ...) with the reduced moduli of its two bodies.
ContactParameters contact_parameters(const Material& m, const ReducedModuli& moduli) {
  // Tangential-to-normal stiffness ratio of Hertz-Mindlin theory for equal materials.
  const double kappa = (1.0 - m.poisson_ratio) / (1.0 - 0.5 * m.poisson_ratio);
  ContactParameters p;
  p.normal_stiffness = m.normal_stiffness_n_m;
  p.tangential_stiffness = kappa * m.normal_stiffness_n_m;
  p.hertz_modulus = 4.0 / 3.0 * moduli.normal;
  p.mindlin_modulus = 8.0 * moduli.shear;
  if (m.normal_model == NormalModel::hertz) {
    p.damping_factor =
        hertz_damping_coefficient(m.restitution, m.tension_cutoff) * std::sqrt(p.hertz_modulus);
    p.tangential_damping_ratio = std::sqrt(4.0 * moduli.shear / moduli.normal);  // sqrt(S_t / S_n)
  } else {
    p.damping_factor = restitution_damping_factor(m.restitution, m.normal_stiffness_n_m);
  }
  p.tension_cutoff = m.tension_cutoff;
  p.friction = m.friction;
  p.rolling_friction = m.rolling_friction;
  p.rolling_reference_speed = m.rolling_reference_speed_m_s;
  p.surface_energy = m.surface_energy_j_m2;
  p.hamaker = m.hamaker_j;
  p.saturation_gap =
      m.surface_energy_j_m2 > 0.0
          ? std::sqrt(m.hamaker_j / (24.0 * std::numbers::pi * m.surface_energy_j_m2))
          : 0.0;
  const AdhesionCutoff cutoff = adhesion_cutoff(m);
  p.cutoff_relative = cutoff.relative;
  p.cutoff_absolute = cutoff.absolute;
  return p;
}

// Equal values stay exact: a pair of one material has that material's constants bit for bit.
double series(double a, double b) {
  return a == b ? a : 2.0 * a * b / (a + b);
}
double geometric_mean(double a, double b) {
  return a == b ? a : std::sqrt(a * b);
}

}  // namespace

std::string time_step_excess(const Material& m, double time_step, double stable) {
  if (!(time_step > stable)) return {};
  return format_number(time_step) + " s exceeds the stable step " + format_number(stable) + " s (" +
         time_step_rule(m) + ")";
}

AdhesionCutoff adhesion_cutoff(const Material& m) {
  return {m.adhesion_cutoff_m > 0.0 ? 0.0 : m.adhesion_cutoff_relative, m.adhesion_cutoff_m};
}

ContactParameters derive_contact_parameters(const Material& m) {
  return contact_parameters(m, reduced_moduli(m, m));
}

ContactParameters derive_pair_parameters(const Material& powder, const Material& body,
                                         const PairValues& pair) {
  Material contact = powder;
  contact.normal_stiffness_n_m = pair.normal_stiffness_n_m.value_or(
      series(powder.normal_stiffness_n_m, body.normal_stiffness_n_m));
  contact.restitution = pair.restitution.value_or(std::min(powder.restitution, body.restitution));
  contact.friction = pair.friction.value_or(std::min(powder.friction, body.friction));
  contact.rolling_friction =
      pair.rolling_friction.value_or(std::min(powder.rolling_friction, body.rolling_friction));
  contact.surface_energy_j_m2 = pair.surface_energy_j_m2.value_or(
      geometric_mean(powder.surface_energy_j_m2, body.surface_energy_j_m2));
  contact.hamaker_j = geometric_mean(powder.hamaker_j, body.hamaker_j);
  return contact_parameters(contact, reduced_moduli(powder, body));
}

ContactParameters with_wall(ContactParameters p, double wall_friction,
                            double surface_energy_factor) {
  p.friction = wall_friction;
  p.surface_energy *= surface_energy_factor;
  p.saturation_gap = p.surface_energy > 0.0
                         ? std::sqrt(p.hamaker / (24.0 * std::numbers::pi * p.surface_energy))
                         : 0.0;
  return p;
}

}  // namespace spreadsim::dem
