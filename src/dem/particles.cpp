#include "dem/particles.hpp"

#include <algorithm>
#include <numbers>

namespace spreadsim::dem {

void ParticleStore::add(std::int64_t particle_id, const Vec3& where, double particle_radius,
                        double density, const Vec3& v, const Vec3& omega) {
  const double m =
      density * 4.0 / 3.0 * std::numbers::pi * particle_radius * particle_radius * particle_radius;
  id.push_back(particle_id);
  radius.push_back(particle_radius);
  mass.push_back(m);
  inverse_mass.push_back(1.0 / m);
  inverse_inertia.push_back(1.0 / (0.4 * m * particle_radius * particle_radius));
  position.push_back(where);
  velocity.push_back(v);
  angular_velocity.push_back(omega);
  force.push_back({});
  torque.push_back({});
}

void ParticleStore::permute(std::span<const std::uint32_t> order) {
  apply_permutation(id, order);
  apply_permutation(radius, order);
  apply_permutation(mass, order);
  apply_permutation(inverse_mass, order);
  apply_permutation(inverse_inertia, order);
  apply_permutation(position, order);
  apply_permutation(velocity, order);
  apply_permutation(angular_velocity, order);
  apply_permutation(force, order);
  apply_permutation(torque, order);
  if (!surface_energy_root.empty()) apply_permutation(surface_energy_root, order);
}

double ParticleStore::kinetic_energy() const {
  double sum = 0.0;
  for (std::size_t i = 0; i < size(); ++i) sum += 0.5 * mass[i] * norm_squared(velocity[i]);
  return sum;
}

double ParticleStore::rotational_energy() const {
  double sum = 0.0;
  for (std::size_t i = 0; i < size(); ++i)
    sum += 0.5 * norm_squared(angular_velocity[i]) / inverse_inertia[i];
  return sum;
}

Vec3 ParticleStore::linear_momentum() const {
  Vec3 sum;
  for (std::size_t i = 0; i < size(); ++i) sum += mass[i] * velocity[i];
  return sum;
}

double ParticleStore::smallest_mass() const {
  return mass.empty() ? 0.0 : *std::min_element(mass.begin(), mass.end());
}

double ParticleStore::largest_radius() const {
  return radius.empty() ? 0.0 : *std::max_element(radius.begin(), radius.end());
}

}  // namespace spreadsim::dem
