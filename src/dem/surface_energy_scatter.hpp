#pragma once
// Surface energies that differ from particle to particle (paper.tex: gamma varies between
// particles "by several orders of magnitude" with their roughness and chemistry). Each particle
// draws a factor f_i of mean 1 from a distribution, reproducibly from the seed and its id alone
// (never from its index or a thread's order); a contact's surface energy is the material's times
// sqrt(f_i f_j), the geometric mean the material pairs use, and a wall's times sqrt(f_i).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace spreadsim::dem {

enum class ScatterDistribution { none, lognormal, normal };
const char* to_string(ScatterDistribution distribution);
ScatterDistribution scatter_distribution_from_string(const std::string& name);  // or throws

struct SurfaceEnergyScatter {
  ScatterDistribution distribution = ScatterDistribution::none;
  double cv = 0.5;  // coefficient of variation of the factor (standard deviation over its mean)
  // The factor is clamped to this range (a normal draw would otherwise go negative).
  double min_factor = 0.01, max_factor = 100.0;
  std::uint64_t seed = 1;
  bool enabled() const { return distribution != ScatterDistribution::none; }
};

// The factor of the particle with this id.
double surface_energy_factor(const SurfaceEnergyScatter& scatter, std::int64_t particle_id);
// sqrt(f) of each particle, in the order of `ids`: what the contacts multiply.
std::vector<double> surface_energy_roots(const SurfaceEnergyScatter& scatter,
                                         std::span<const std::int64_t> ids);

}  // namespace spreadsim::dem
