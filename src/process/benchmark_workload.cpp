#include "process/benchmark_workload.hpp"

#include <algorithm>

#include "core/data_dir.hpp"
#include "core/error.hpp"
#include "io/particle_table.hpp"
#include "spreadsim/build_info.hpp"

namespace spreadsim::process {

const std::vector<std::string>& benchmark_workload_names() {
  static const std::vector<std::string> names{"cohesive-pack", "cohesive-pile"};
  return names;
}

std::filesystem::path default_workload_particles(const std::string& name) {
  return workload_particles_in(build_info::shared_dir, name);
}

std::filesystem::path workload_particles_in(const std::filesystem::path& shared,
                                            const std::string& name) {
  const auto file = shared / "bench" / name / "particles.txt";
  if (std::filesystem::is_regular_file(file)) return file;
  // Nothing is downloaded: say where the state goes, or how to make the pack's.
  const std::string make =
      name == "cohesive-pack"
          ? "make it with `python3 " +
                (data_dir() / "bench/workloads/cohesive-pack/make_particles.py").string() +
                "` (deterministic; writes particles.txt in the current folder) and pass "
                "--particles particles.txt"
          : "copy the shared workload's particles.txt there (it is a settled state, not generated)";
  throw Error("the " + name + " workload's state is not at " + file.string() +
              " (the shared folder, SPREADSIM_SHARED_DIR at configure time): " + make +
              ", or pass --particles FILE");
}

BenchmarkWorkload load_benchmark_workload(const std::string& name,
                                          const std::filesystem::path& particles_file) {
  const auto& names = benchmark_workload_names();
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw Error("unknown benchmark workload '" + name + "' (cohesive-pack, cohesive-pile)");
  BenchmarkWorkload w;
  w.name = name;
  w.settings.domain = {{0.0, 0.0, 0.0}, {3e-3, 1e-3, 4e-3}, {true, true, false}};
  w.settings.gravity = {0.0, 0.0, -9.81};
  w.settings.time_step = 1e-7;
  w.settings.neighbours.skin = 10e-6;
  for (const auto& r : io::read_particle_table(particles_file))
    w.particles.add(r.id, r.position, 0.5 * r.diameter, w.settings.material.density_kg_m3,
                    r.velocity, r.angular_velocity);
  dem::PlaneWall floor;
  floor.point = {0.0, 0.0, 0.0};
  floor.normal = {0.0, 0.0, 1.0};
  floor.friction = w.settings.material.friction;
  w.walls.push_back(floor);
  return w;
}

}  // namespace spreadsim::process
