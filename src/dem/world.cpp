#include "dem/world.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <memory>
#include <string>
#include <utility>
#include <variant>

#include "core/error.hpp"
#include "dem/surface_energy_scatter.hpp"

namespace spreadsim::dem {

World::World(SimulationSettings run_settings, ParticleStore store,
             std::vector<PlaneWall> plane_walls, std::vector<MeshWall> bodies)
    : settings(std::move(run_settings)),
      particles(std::move(store)),
      walls(std::move(plane_walls)),
      meshes(std::move(bodies)),
      pair_parameters(derive_contact_parameters(settings.material)) {
  if (particles.size() == 0) throw Error("the simulation has no particles");
  assign_surface_energies();
  const double stable = stable_time_step();
  time_step = settings.time_step > 0.0 ? settings.time_step : stable;
  const std::string excess = time_step_excess(settings.material, time_step, stable);
  if (!excess.empty() && !settings.allow_unstable_time_step)
    throw Error("time step " + excess + "; set allow_unstable_time_step = true to force it");
  const auto add_boundary = [&](const auto& boundary) {
    wall_parameters.push_back(boundary.contact ? *boundary.contact
                                               : with_wall(pair_parameters, boundary.friction,
                                                           boundary.surface_energy_factor));
    wall_history.emplace_back(particles.size());
    wall_touching.emplace_back(particles.size(), 0);
  };
  for (const auto& wall : walls) add_boundary(wall);
  for (const auto& mesh : meshes) {
    const auto* triangles = std::get_if<std::shared_ptr<const geometry::MeshIndex>>(&mesh.surface);
    if (triangles && !*triangles) throw Error("body '" + mesh.name + "' has no surface");
    if (mesh.driven && !(mesh.driven->mass_kg > 0.0 && mesh.driven->drive))
      throw Error("body '" + mesh.name + "': a driven axis needs a positive mass and a drive");
    add_boundary(mesh);
  }
  mesh_loads.assign(meshes.size(), {});
  driven_states.assign(meshes.size(), {});
  settings.neighbours = with_reach_of(settings.material, settings.neighbours);
}

double World::stable_time_step() const {
  return default_time_step(settings.material, particles.smallest_mass());
}

std::size_t World::touching(std::size_t boundary) const {
  const std::vector<std::uint8_t>& flags = wall_touching[boundary];
  return static_cast<std::size_t>(std::count(flags.begin(), flags.end(), std::uint8_t{1}));
}

std::vector<std::uint32_t> World::particles_to_keep() const {
  const auto& regions = settings.keep_regions;
  std::vector<std::uint32_t> keep;
  if (regions.empty()) return keep;
  for (std::uint32_t i = 0; i < particles.size(); ++i) {
    const Vec3 x = settings.domain.wrapped(particles.position[i]);
    if (std::any_of(regions.begin(), regions.end(), [&](const Bounds& b) { return b.contains(x); }))
      keep.push_back(i);
  }
  return keep;
}

void World::assign_surface_energies() {
  const SurfaceEnergyScatter& scatter = settings.material.surface_energy_scatter;
  particles.surface_energy_root.clear();
  if (scatter.enabled())
    particles.surface_energy_root = surface_energy_roots(scatter, particles.id);
}

std::optional<Instability> World::find_instability(double speed_limit_m_s) const {
  const auto& p = particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double speed = norm(p.velocity[i]);
    const Vec3& x = p.position[i];
    const bool finite = std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z) &&
                        std::isfinite(speed) && std::isfinite(norm(p.angular_velocity[i]));
    if (!finite || speed > speed_limit_m_s) return Instability{p.id[i], x, speed};
  }
  return std::nullopt;
}

namespace {
// The particle arrays, in one order for writing (const store) and reading.
template <typename Archive, typename Store>
void transfer_particles(Archive& archive, Store& p) {
  archive.array(p.id);
  archive.array(p.radius);
  archive.array(p.mass);
  archive.array(p.inverse_mass);
  archive.array(p.inverse_inertia);
  archive.array(p.position);
  archive.array(p.velocity);
  archive.array(p.angular_velocity);
  archive.array(p.force);
  archive.array(p.torque);
}

// The axes' states of a checkpoint (`saved`: it holds them; else they are at rest), checked
// against the bodies' axes, which they then place.
void restore_driven_axes(World& world, BinaryReader& in, bool saved) {
  auto& driven_states = world.driven_states;
  auto& meshes = world.meshes;
  if (saved)
    in.array(driven_states);
  else
    driven_states.assign(meshes.size(), {});
  if (driven_states.size() != meshes.size()) throw Error(in.source() + ": inconsistent body axes");
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    MeshWall& body = meshes[m];
    const DrivenAxisState& state = driven_states[m];
    if (!body.driven) {
      if (state.displacement_m != 0.0 || state.velocity_m_s != 0.0 || state.samples != 0)
        throw Error(in.source() + ": body '" + body.name +
                    "' moved on a driven axis that this scenario does not give it");
      continue;
    }
    if (!saved && world.time >= body.driven->start_s)
      throw Error(in.source() + ": a checkpoint after the start of the driven axis of body '" +
                  body.name + "', without the axis' state");
    place_on_axis(body.motion, *body.driven, state);
  }
}

}  // namespace

void World::save_particles(BinaryWriter& out) const {
  out.value(time_step);
  out.value(time);
  out.value(steps);
  out.value(removed);
  transfer_particles(out, particles);
}

void World::save_boundaries(BinaryWriter& out) const {
  out.value(static_cast<std::uint64_t>(wall_history.size()));
  for (std::size_t b = 0; b < wall_history.size(); ++b) {
    out.array(wall_history[b]);
    out.array(wall_touching[b]);
  }
  out.array(mesh_loads);
  out.array(driven_states);
}

void World::restore_particles(BinaryReader& in) {
  if (in.value<double>() != time_step)
    throw Error(in.source() +
                ": the checkpoint was made with another time step than this scenario gives");
  auto& p = particles;
  in.value(time);
  in.value(steps);
  in.value(removed);
  transfer_particles(in, p);
  assign_surface_energies();
  const std::size_t n = p.size();
  for (const std::size_t size : {p.radius.size(), p.mass.size(), p.inverse_mass.size(),
                                 p.inverse_inertia.size(), p.position.size(), p.velocity.size(),
                                 p.angular_velocity.size(), p.force.size(), p.torque.size()})
    if (size != n) throw Error(in.source() + ": inconsistent particle arrays");
}

void World::restore_boundaries(BinaryReader& in, bool with_axes) {
  const std::size_t n = particles.size();
  if (in.value<std::uint64_t>() != wall_history.size())
    throw Error(in.source() +
                ": the checkpoint has another number of walls and bodies than this scenario");
  for (std::size_t b = 0; b < wall_history.size(); ++b) {
    in.array(wall_history[b]);
    in.array(wall_touching[b]);
    if (wall_history[b].size() != n || wall_touching[b].size() != n)
      throw Error(in.source() + ": inconsistent wall contact history");
  }
  in.array(mesh_loads);
  if (mesh_loads.size() != meshes.size()) throw Error(in.source() + ": inconsistent body loads");
  restore_driven_axes(*this, in, with_axes);
}

}  // namespace spreadsim::dem
