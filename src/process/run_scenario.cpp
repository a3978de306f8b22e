#include "process/run_scenario.hpp"
#include "process/scenario_sections.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/progress.hpp"
#include "geometry/shapes.hpp"
#include "io/report_files.hpp"
#include "io/run_folder.hpp"
#include "io/thermo_log.hpp"
#include "io/vtk_writer.hpp"
#include "spreadsim/build_info.hpp"

namespace spreadsim::process {
namespace {

// An explicit run has no speed limit, but a state that is not finite is never a result.
void require_finite_state(const dem::Simulation& sim) {
  const auto bad = sim.find_instability(std::numeric_limits<double>::infinity());
  if (!bad) return;
  throw RunFailed("the run went unstable at t = " + format_number(sim.time()) + " s: particle " +
                  std::to_string(bad->particle_id) +
                  " has a position or velocity that is not finite (overlapping particles in the "
                  "input, or too large a "
                  "simulation.time_step_s); nothing was written");
}

}  // namespace

nlohmann::json state_metrics(const dem::Simulation& sim) {
  const auto& p = sim.particles();
  std::size_t outside = 0;
  for (const auto& x : p.position)
    outside += !sim.settings().domain.contains(sim.settings().domain.wrapped(x));
  const Vec3 momentum = p.linear_momentum();
  double centre_height_sum = 0.0, top_height_max = -1e300;
  for (std::size_t i = 0; i < p.size(); ++i) {
    centre_height_sum += p.position[i].z;
    top_height_max = std::max(top_height_max, p.position[i].z + p.radius[i]);
  }
  return {{"particles", p.size()},
          {"steps", sim.counters().steps},
          {"time_step_s", sim.time_step()},
          {"simulated_time_s", sim.time()},
          {"kinetic_energy_j", p.kinetic_energy()},
          {"rotational_energy_j", p.rotational_energy()},
          {"elastic_energy_j", sim.elastic_energy()},
          {"linear_momentum_kg_m_s", {momentum.x, momentum.y, momentum.z}},
          {"touching_pairs", sim.touching_pairs()},
          {"neighbour_pairs", sim.neighbours().pair_count()},
          {"neighbour_builds", sim.counters().neighbour_builds},
          {"particles_outside_domain", outside},
          {"centre_height_mean_m", centre_height_sum / static_cast<double>(p.size())},
          {"top_height_max_m", top_height_max}};
}

namespace {

// The plane walls as they cut the domain now, for the frames: wall_0, wall_1, ...
std::vector<geometry::TriangleMesh> wall_surfaces(const dem::Simulation& sim) {
  const dem::Domain& domain = sim.settings().domain;
  std::vector<geometry::TriangleMesh> surfaces;
  for (std::size_t w = 0; w < sim.walls().size(); ++w) {
    const dem::PlaneWall& wall = sim.walls()[w];
    surfaces.push_back(
        geometry::plane_in_box(wall.point_at(sim.time()), wall.normal, {domain.min, domain.max}));
    surfaces.back().name = "wall_" + std::to_string(w);
  }
  return surfaces;
}

// The first multiple of `every` after `step`.
std::int64_t next_multiple(std::int64_t step, std::int64_t every) {
  return (step / every + 1) * every;
}

}  // namespace

ExplicitRunPlan plan_explicit_run(const ExplicitScenario& scenario) {
  const double dt = scenario.simulation.time_step;
  ExplicitRunPlan plan;
  plan.steps = steps_for(scenario.duration_s, dt);
  if (scenario.output.frames_every_s)
    plan.frame_every = steps_between_frames(*scenario.output.frames_every_s, dt, plan.steps);
  plan.thermo_every = io::thermo_every_steps(scenario.output.thermo_every_s, dt, plan.steps);
  return plan;
}

nlohmann::json run_explicit_scenario(const ExplicitScenario& scenario, const RunOptions& options) {
  const auto [steps, frame_every, thermo_every] = plan_explicit_run(scenario);
  dem::Simulation sim(scenario.simulation, scenario.particle_store(), scenario.walls);
  io::RunFolder folder(options.out_dir);
  io::ThermoLog thermo = io::ThermoLog::start(folder.file("thermo.csv"), sim.meshes());
  thermo.write(sim, "run");

  std::optional<io::FrameSeries> frames;
  const auto write_frame = [&] {
    if (frames)
      frames->write(sim.particles(), sim.contact_counts(), sim.time(), wall_surfaces(sim));
  };
  if (scenario.output.frames_every_s) frames.emplace(folder.path());
  write_frame();

  Progress progress(scenario.name, steps, options.progress);
  const auto start = std::chrono::steady_clock::now();
  for (std::int64_t s = 0; s < steps;) {
    // Up to the next step with a duty after it, in one call (dem/velocity_verlet.hpp).
    const std::int64_t next =
        std::min({steps, next_multiple(s, thermo_every), next_multiple(s, guard_every_steps),
                  frames ? next_multiple(s, frame_every) : steps});
    sim.run(next - s);
    s = next;
    if (frames && s % frame_every == 0) write_frame();
    if (s % thermo_every == 0 || s == steps) thermo.write(sim, "run");
    if (s % guard_every_steps == 0 || s == steps) require_finite_state(sim);
    progress.update(s);
  }
  const double wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.finish();
  if (frames) frames->finish();

  io::write_particle_csv(folder.file(scenario.output.final_state_csv), sim.particles());
  const toml::table resolved = scenario.resolved();
  write_resolved_scenario(folder.file("scenario.toml"), resolved);
  nlohmann::json metrics = state_metrics(sim);
  metrics["wall_time_s"] = wall_time;
  metrics["threads"] = omp_get_max_threads();
  metrics["particle_steps_per_s"] =
      wall_time > 0 ? sim.particles().size() * steps / wall_time : 0.0;
  metrics["frames"] = frames ? frames->count() : 0;
  metrics["spreadsim_version"] = build_info::version;
  metrics["spreadsim_commit"] = build_info::commit();
  metrics["scenario"] = to_json(resolved);
  io::write_json_file(folder.file("metrics.json"), metrics);
  folder.commit();
  return metrics;
}

}  // namespace spreadsim::process
