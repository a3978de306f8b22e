#pragma once
// The shared throughput workloads (shared/bench/cohesive-pack, cohesive-pile): the study's
// material in a 3 x 1 x 4 mm box, periodic in x and y, adhesive floor, dt 1e-7 s, skin 10 um.
#include <filesystem>
#include <string>
#include <vector>

#include "dem/simulation.hpp"

namespace spreadsim::process {

struct BenchmarkWorkload {
  std::string name;
  dem::SimulationSettings settings;
  dem::ParticleStore particles;
  std::vector<dem::PlaneWall> walls;
};

const std::vector<std::string>& benchmark_workload_names();
// The workload's state in the shared folder this build was configured with; an error that says
// where it goes and how to make or place it when it is missing (nothing is downloaded).
std::filesystem::path default_workload_particles(const std::string& name);
std::filesystem::path workload_particles_in(const std::filesystem::path& shared,
                                            const std::string& name);
BenchmarkWorkload load_benchmark_workload(const std::string& name,
                                          const std::filesystem::path& particles_file);

}  // namespace spreadsim::process
