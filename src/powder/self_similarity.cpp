#include "powder/self_similarity.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "core/format.hpp"

namespace spreadsim::powder {
namespace {

void require_positive(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw Error(std::string(what) + " must be positive, got " + format_number(value));
}

void check_powder(const CohesivePowder& p) {
  if (!(p.surface_energy_j_m2 >= 0.0) || !std::isfinite(p.surface_energy_j_m2))
    throw Error("surface energy must be zero or positive, got " +
                format_number(p.surface_energy_j_m2, "J/m^2"));
  require_positive(p.density_kg_m3, "density");
  require_positive(p.d50_m, "D50");
  require_positive(p.gravity_m_s2, "gravity");
}

}  // namespace

double cohesion_gravity_ratio(const CohesivePowder& p) {
  check_powder(p);
  const double radius_m = 0.5 * p.d50_m;
  return p.surface_energy_j_m2 / (p.density_kg_m3 * p.gravity_m_s2 * radius_m * radius_m);
}

double pull_off_weight_ratio(const CohesivePowder& p) {
  check_powder(p);
  const double radius_m = 0.5 * p.d50_m;
  const double pull_off_n = 4.0 * std::numbers::pi * p.surface_energy_j_m2 * (0.5 * radius_m);
  const double mass_kg = p.density_kg_m3 * 4.0 / 3.0 * std::numbers::pi * std::pow(radius_m, 3);
  return pull_off_n / (mass_kg * p.gravity_m_s2);
}

double self_similar_surface_energy_j_m2(double surface_energy_coarse_j_m2, double d50_coarse_m,
                                        double d50_fine_m) {
  check_powder({surface_energy_coarse_j_m2, 1.0, d50_coarse_m});
  require_positive(d50_fine_m, "fine D50");
  const double size_ratio = d50_coarse_m / d50_fine_m;
  return size_ratio * size_ratio * surface_energy_coarse_j_m2;
}

}  // namespace spreadsim::powder
