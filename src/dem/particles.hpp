#pragma once
// Structure-of-arrays store of spherical particles (6 degrees of freedom each).
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec3.hpp"

namespace spreadsim::dem {

struct ParticleStore {
  std::vector<std::int64_t> id;
  std::vector<double> radius;
  std::vector<double> mass;
  std::vector<double> inverse_mass;
  std::vector<double> inverse_inertia;  // solid sphere: I = 0.4 m R^2
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<Vec3> angular_velocity;
  std::vector<Vec3> force;
  std::vector<Vec3> torque;
  // sqrt of each particle's surface-energy factor (dem/surface_energy_scatter.hpp); empty when
  // every factor is 1. The engine fills it from the ids.
  std::vector<double> surface_energy_root;

  std::size_t size() const { return id.size(); }
  void add(std::int64_t particle_id, const Vec3& where, double particle_radius, double density,
           const Vec3& v = {}, const Vec3& omega = {});
  // Reorders every field so that new index k holds the particle that was at order[k] (dropping
  // the particles `order` does not name).
  void permute(std::span<const std::uint32_t> order);

  double kinetic_energy() const;     // sum of m v^2 / 2
  double rotational_energy() const;  // sum of I w^2 / 2
  Vec3 linear_momentum() const;
  double smallest_mass() const;
  double largest_radius() const;
};

// Applies `order` (new index k <- old index order[k]) to any per-particle array. An order shorter
// than the array keeps only the particles it names.
template <typename T>
void apply_permutation(std::vector<T>& values, std::span<const std::uint32_t> order) {
  std::vector<T> reordered(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) reordered[k] = values[order[k]];
  values.swap(reordered);
}

}  // namespace spreadsim::dem
