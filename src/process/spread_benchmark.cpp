#include "process/spread_benchmark.hpp"

#include <algorithm>

#include "core/data_dir.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/progress.hpp"
#include "io/checkpoint.hpp"
#include "process/preparation.hpp"
#include "process/run_spreading.hpp"
#include "process/spreading_setup.hpp"

namespace spreadsim::process {
namespace {

namespace fs = std::filesystem;

void prepare_once(const std::string& name, const fs::path& prepared, std::ostream* progress) {
  if (fs::is_directory(prepared)) return;
  SpreadingRunOptions options;
  options.out_dir = prepared;
  options.progress = progress;
  options.preparation_only = true;
  const fs::path partial = prepared.string() + ".partial";
  options.restart = io::has_checkpoint(partial);
  if (options.restart) {
    run_spreading(scenario_of_work_folder(partial), options);
    return;
  }
  ConfigDocument document = ConfigDocument::from_file(spread_benchmark_scenario(name));
  SpreadingScenario scenario = read_spreading_scenario(document);
  scenario.output.frames_every_s.reset();  // a benchmark's preparation needs no pictures
  run_spreading(scenario, options);
}

std::size_t tool_index(const dem::Simulation& sim) {
  const auto& meshes = sim.meshes();
  const auto it =
      std::find_if(meshes.begin(), meshes.end(), [](const auto& m) { return m.name == "tool"; });
  if (it == meshes.end()) throw Error("the spreading set-up has no tool");
  return static_cast<std::size_t>(it - meshes.begin());
}

// Steps the prepared state on until the tool carries a load.
void advance_to_heap(dem::Simulation& sim, std::size_t tool, const StageTimes& stages,
                     std::ostream* progress) {
  const auto total =
      static_cast<std::int64_t>((stages.spread_end_s - sim.time()) / sim.time_step());
  Progress bar("to the heap", total, progress, 2.0);
  for (std::int64_t s = 1; s <= total; ++s) {
    sim.step();
    if (sim.time() >= stages.lift_end_s && norm_squared(sim.mesh_loads()[tool].force) > 0.0) {
      bar.finish();
      return;
    }
    bar.update(s, "t = " + format_number(sim.time()) + " s");
  }
  throw Error("the tool never touched the powder in the spread stage");
}

}  // namespace

const std::vector<std::string>& spread_benchmark_names() {
  static const std::vector<std::string> names{"paper-spread", "demo-spread"};
  return names;
}

fs::path spread_benchmark_scenario(const std::string& name) {
  const fs::path root = data_dir();
  if (name == "paper-spread")
    return root / "scenarios/paper/gamma_1_substrate_1/transverse_oscillation.toml";
  if (name == "demo-spread") return root / "scenarios/spreading_demo/spreading_demo.toml";
  throw Error("unknown spread workload '" + name + "' (paper-spread or demo-spread)");
}

SpreadBenchmark load_spread_benchmark(const std::string& name, const fs::path& folder,
                                      std::ostream* progress) {
  const fs::path prepared = folder / "preparation";
  SpreadBenchmark bench;
  bench.prepared_now = !fs::is_regular_file(folder / "at_heap.bin");
  prepare_once(name, prepared, progress);
  const SpreadingSetup setup = build_spreading_setup(scenario_of_work_folder(prepared));
  bench.simulation = std::make_unique<dem::Simulation>(setup.simulation, setup.particles,
                                                       std::vector<dem::PlaneWall>{}, setup.bodies);
  bench.tool = tool_index(*bench.simulation);
  const fs::path at_heap = folder / "at_heap.bin";
  const io::StateKey key{preparation_key(setup.resolved), (prepared / "scenario.toml").string()};
  if (!bench.prepared_now) {
    io::read_checkpoint(at_heap, *bench.simulation, key);
    return bench;
  }
  io::read_checkpoint(io::checkpoint_in(prepared), *bench.simulation, key);
  advance_to_heap(*bench.simulation, bench.tool, setup.stages, progress);
  io::write_checkpoint(at_heap, *bench.simulation, {}, key);
  return bench;
}

}  // namespace spreadsim::process
