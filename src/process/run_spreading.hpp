#pragma once
// Runs a spreading scenario through its stages into a run folder: progress with stage and ETA,
// frames of particles and bodies, checkpoints and restart, the runaway guard, and the layer
// analysis at the end (metrics.json, layer.json, pictures).
#include <filesystem>
#include <optional>
#include <ostream>

#include <nlohmann/json.hpp>

#include "process/spreading_scenario.hpp"

namespace spreadsim::process {

struct SpreadingRunOptions {
  std::filesystem::path out_dir;
  std::ostream* progress = nullptr;   // progress lines; null for silence
  bool restart = false;               // continue `<out_dir>.partial` from its checkpoint
  std::optional<double> pause_at_s;   // write a checkpoint at this simulated time and stop
};

struct SpreadingOutcome {
  bool finished = false;              // false: paused, the work folder holds a checkpoint
  std::filesystem::path folder;       // the run folder, or the work folder when paused
  nlohmann::json metrics;             // metrics.json (finished runs)
};

// Throws spreadsim::Error when the run goes unstable (the work folder keeps the last good
// checkpoint) or cannot be written.
SpreadingOutcome run_spreading(const SpreadingScenario& scenario, const SpreadingRunOptions& options);

// The scenario a work folder was started with (its resolved scenario.toml).
SpreadingScenario scenario_of_work_folder(const std::filesystem::path& partial_folder);

}  // namespace spreadsim::process
