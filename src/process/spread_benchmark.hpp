#pragma once
// The spreading job's own throughput workloads: the spread stage of a spreading scenario, from the
// moment the tool first touches the powder. `paper-spread` is the reference study's case
// (scenarios/paper/gamma_1_substrate_1/transverse_oscillation.toml, 42,000 particles),
// `demo-spread` the default job (scenarios/spreading_demo/, 2,500 particles).
//
// The starting state is made from the repository alone, once, in a folder the caller names:
// `preparation/` (spreadsim prepare) and `at_heap.bin`, the checkpoint of the first step of the
// spread stage at which the tool carries a load. Later runs start from that file.
#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "dem/simulation.hpp"

namespace spreadsim::process {

const std::vector<std::string>& spread_benchmark_names();
// The scenario file a spread workload runs.
std::filesystem::path spread_benchmark_scenario(const std::string& name);

struct SpreadBenchmark {
  std::unique_ptr<dem::Simulation> simulation;
  std::size_t tool = 0;  // the tool's index among the simulation's meshes
  bool prepared_now = false;
};

// The simulation at the heap, from `folder` (made there first when it is not: progress lines on
// `progress`, which may be null).
SpreadBenchmark load_spread_benchmark(const std::string& name, const std::filesystem::path& folder,
                                      std::ostream* progress);

}  // namespace spreadsim::process
