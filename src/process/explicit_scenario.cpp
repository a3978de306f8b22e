#include "process/explicit_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/error.hpp"
#include "core/format.hpp"
#include "process/scenario_sections.hpp"

namespace spreadsim::process {
namespace {

dem::Domain read_domain(const ConfigSection& s) {
  dem::Domain d;
  d.min = s.required_vec3("min_m");
  d.max = s.required_vec3("max_m");
  d.periodic = s.bool3("periodic", {false, false, false});
  for (int axis = 0; axis < 3; ++axis)
    require(d.max[axis] > d.min[axis], s, "max_m", "must exceed min_m on every axis");
  return d;
}

// A wall of the powder's material with its own friction and surface energy factor, or of a
// material of `bodies` (its name in `material_name`).
dem::PlaneWall read_wall(const ConfigSection& s, const dem::Material& material,
                         const BodyMaterials& bodies, std::string& material_name) {
  s.choice("type", "plane", {"plane"});
  dem::PlaneWall w;
  w.point = s.required_vec3("point_m");
  const Vec3 normal = s.required_vec3("normal");
  require(norm(normal) > 0.0, s, "normal", "must not be the zero vector");
  // Rescaled only when not already unit length, so that a resolved scenario reads back exactly.
  const double length = norm(normal);
  w.normal = std::abs(length - 1.0) > 4e-16 ? (1.0 / length) * normal : normal;
  w.velocity = s.vec3("velocity_m_s", {});
  material_name = read_material_name(s, bodies);
  if (!material_name.empty()) {
    w.contact = bodies.contact(material, material_name);
    return w;
  }
  w.friction = s.number("friction", material.friction);
  require(w.friction >= 0.0, s, "friction", "must not be negative");
  w.surface_energy_factor = s.number("surface_energy_factor", 1.0);
  require(w.surface_energy_factor >= 0.0, s, "surface_energy_factor", "must not be negative");
  return w;
}

double smallest_mass(const std::vector<io::ParticleRecord>& particles, double density) {
  double d_min = particles.front().diameter;
  for (const auto& p : particles) d_min = std::min(d_min, p.diameter);
  return density * std::numbers::pi / 6.0 * d_min * d_min * d_min;
}

void check_inside(const ExplicitScenario& sc, const ConfigSection& particles) {
  for (const auto& p : sc.particles)
    if (!sc.simulation.domain.contains(p.position))
      particles.fail("file", "particle " + std::to_string(p.id) + " at (" +
                                 format_number(p.position.x) + ", " + format_number(p.position.y) +
                                 ", " + format_number(p.position.z) +
                                 ") m lies outside the domain");
}

void check_periodic_lengths(const ExplicitScenario& sc, const ConfigSection& domain) {
  double r_max = 0.0;
  for (const auto& p : sc.particles) r_max = std::max(r_max, 0.5 * p.diameter);
  const double needed =
      dem::shortest_periodic_length(sc.simulation.material, sc.simulation.neighbours, r_max);
  for (int axis = 0; axis < 3; ++axis)
    if (sc.simulation.domain.periodic[axis] && sc.simulation.domain.length(axis) < needed)
      domain.fail("periodic", "periodic length along " + std::string(1, "xyz"[axis]) + " (" +
                                  format_number(sc.simulation.domain.length(axis)) +
                                  " m) must be at least three interaction ranges (" +
                                  format_number(needed) + " m)");
}

}  // namespace

ExplicitScenario read_explicit_scenario(ConfigDocument& document) {
  ConfigSection root = document.root();
  ExplicitScenario sc;
  sc.name = std::filesystem::path(document.source_name()).stem().string();
  const ConfigSection domain = root.section("domain");
  sc.simulation.domain = read_domain(domain);

  const ConfigSection sim = root.section("simulation");
  sc.duration_s = sim.required_number("duration_s");
  require(sc.duration_s > 0.0, sim, "duration_s", "must be positive");
  sc.simulation.gravity = sim.vec3("gravity_m_s2", {0.0, 0.0, -9.81});
  sc.simulation.allow_unstable_time_step = sim.boolean("allow_unstable_time_step", false);
  sc.simulation.material = read_powder_material(root.section("material"));

  const ConfigSection particles = root.section("particles");
  sc.particles_file = particles.existing_file("file");
  try {
    sc.particles = io::read_particle_table(sc.particles_file);
  } catch (const Error& e) {
    particles.fail("file", e.what());
  }
  check_inside(sc, particles);

  double d_max = 0.0;
  for (const auto& p : sc.particles) d_max = std::max(d_max, p.diameter);
  sc.simulation.neighbours.skin = sim.number("neighbour_skin_m", 0.25 * d_max);
  require(sc.simulation.neighbours.skin > 0.0, sim, "neighbour_skin_m", "must be positive");
  sc.simulation.neighbours.resort_every_builds = static_cast<int>(sim.integer(
      "resort_every_builds", sc.simulation.neighbours.resort_every_builds, 0, 1'000'000));
  require(sc.simulation.neighbours.resort_every_builds >= 0, sim, "resort_every_builds",
          "must not be negative");
  check_periodic_lengths(sc, domain);

  const double stable = dem::default_time_step(
      sc.simulation.material, smallest_mass(sc.particles, sc.simulation.material.density_kg_m3));
  sc.simulation.time_step = sim.number("time_step_s", stable);
  require(sc.simulation.time_step > 0.0, sim, "time_step_s", "must be positive");
  const std::string excess =
      dem::time_step_excess(sc.simulation.material, sc.simulation.time_step, stable);
  if (!excess.empty() && !sc.simulation.allow_unstable_time_step)
    sim.fail("time_step_s",
             excess + "; set simulation.allow_unstable_time_step = true to force it");

  sc.body_materials = read_body_materials(root, sc.simulation.material);
  for (const auto& wall : root.table_array("walls"))
    sc.walls.push_back(read_wall(wall, sc.simulation.material, sc.body_materials,
                                 sc.wall_materials.emplace_back()));

  const ConfigSection output = root.section("output");
  sc.output.final_state_csv = read_final_state_csv(output, sc.output.final_state_csv);
  sc.output.frames_every_s = optional_positive(output, "frames_every_s");
  sc.output.thermo_every_s = optional_positive(output, "thermo_every_s");
  document.reject_unknown_keys();
  return sc;
}

dem::ParticleStore ExplicitScenario::particle_store() const {
  dem::ParticleStore store;
  for (const auto& p : particles)
    store.add(p.id, p.position, 0.5 * p.diameter, simulation.material.density_kg_m3, p.velocity,
              p.angular_velocity);
  return store;
}

toml::table ExplicitScenario::resolved() const {
  const auto& d = simulation.domain;
  toml::array walls_out;
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const dem::PlaneWall& w = walls[k];
    toml::table wall{{"type", "plane"},
                     {"point_m", to_array(w.point)},
                     {"normal", to_array(w.normal)},
                     {"velocity_m_s", to_array(w.velocity)}};
    if (k < wall_materials.size() && !wall_materials[k].empty()) {
      wall.insert("material", wall_materials[k]);
    } else {
      wall.insert("friction", w.friction);
      wall.insert("surface_energy_factor", w.surface_energy_factor);
    }
    walls_out.push_back(std::move(wall));
  }
  toml::table output_out{{"final_state_csv", output.final_state_csv}};
  if (output.frames_every_s) output_out.insert("frames_every_s", *output.frames_every_s);
  if (output.thermo_every_s) output_out.insert("thermo_every_s", *output.thermo_every_s);
  toml::table t{
      {"domain",
       toml::table{{"min_m", to_array(d.min)},
                   {"max_m", to_array(d.max)},
                   {"periodic", toml::array{d.periodic[0], d.periodic[1], d.periodic[2]}}}},
      {"simulation",
       toml::table{{"duration_s", duration_s},
                   {"time_step_s", simulation.time_step},
                   {"allow_unstable_time_step", simulation.allow_unstable_time_step},
                   {"gravity_m_s2", to_array(simulation.gravity)},
                   {"neighbour_skin_m", simulation.neighbours.skin},
                   {"resort_every_builds", simulation.neighbours.resort_every_builds}}},
      {"material", material_table(simulation.material)},
      {"particles", toml::table{{"file", std::filesystem::absolute(particles_file).string()}}},
      {"output", output_out}};
  if (!walls_out.empty()) t.insert("walls", walls_out);
  insert_body_materials(t, body_materials);
  return t;
}

}  // namespace spreadsim::process
