#include "dem/surface_energy_scatter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/standard_normal.hpp"

namespace spreadsim::dem {
namespace {

// SplitMix64's finaliser (Steele, Lea and Flood 2014): every bit of the input moves every bit
// of the output, so neighbouring ids draw unrelated numbers.
std::uint64_t mixed(std::uint64_t x) {
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace

const char* to_string(ScatterDistribution distribution) {
  switch (distribution) {
    case ScatterDistribution::lognormal:
      return "lognormal";
    case ScatterDistribution::normal:
      return "normal";
    default:
      return "none";
  }
}

ScatterDistribution scatter_distribution_from_string(const std::string& name) {
  if (name == "lognormal") return ScatterDistribution::lognormal;
  if (name == "normal") return ScatterDistribution::normal;
  if (name == "none") return ScatterDistribution::none;
  throw std::invalid_argument("unknown surface energy distribution '" + name + "'");
}

double surface_energy_factor(const SurfaceEnergyScatter& s, std::int64_t particle_id) {
  if (!s.enabled()) return 1.0;
  const std::uint64_t key = mixed(s.seed) ^ static_cast<std::uint64_t>(particle_id);
  const double z = standard_normal_quantile(open_unit_interval(mixed(key + 0x9e3779b97f4a7c15ull)));
  double f = 1.0 + s.cv * z;
  if (s.distribution == ScatterDistribution::lognormal) {
    // ln f ~ N(-sigma^2 / 2, sigma^2) has mean 1 and coefficient of variation cv.
    const double variance = std::log1p(s.cv * s.cv);
    f = std::exp(std::sqrt(variance) * z - 0.5 * variance);
  }
  return std::clamp(f, s.min_factor, s.max_factor);
}

std::vector<double> surface_energy_roots(const SurfaceEnergyScatter& s,
                                         std::span<const std::int64_t> ids) {
  std::vector<double> roots(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k)
    roots[k] = std::sqrt(surface_energy_factor(s, ids[k]));
  return roots;
}

}  // namespace spreadsim::dem
