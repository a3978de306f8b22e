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
  std::ostream* progress = nullptr;  // progress lines; null for silence
  bool restart = false;              // continue `<out_dir>.partial` from its checkpoint
  std::optional<double> pause_at_s;  // write a checkpoint at this simulated time and stop
  // Stop after the last step before the spread stage and keep the state as a preparation
  // (process/preparation.hpp): `out_dir` becomes a preparation folder.
  bool preparation_only = false;
  // Start from the prepared state in this folder instead of preparing (its preparation keys must
  // be the scenario's).
  std::optional<std::filesystem::path> from_preparation;
};

struct SpreadingOutcome {
  bool finished = false;         // false: paused, the work folder holds a checkpoint
  bool preparation = false;      // a finished preparation (SpreadingRunOptions::preparation_only)
  std::filesystem::path folder;  // the run (or preparation) folder, or the work folder when paused
  nlohmann::json metrics;  // metrics.json (finished runs); time, steps, wall time (preparations)
  bool explicit_particles = false;  // an explicit-particle run (process::run_document)
};

// A restart continues a preparation as a preparation. Throws spreadsim::Error when the run goes
// unstable (the work folder keeps the last good checkpoint) or cannot be written.
SpreadingOutcome run_spreading(const SpreadingScenario& scenario,
                               const SpreadingRunOptions& options);

// The scenario a work folder, or a finished run's folder, was started with (its resolved
// scenario.toml).
SpreadingScenario scenario_of_work_folder(const std::filesystem::path& partial_folder);

}  // namespace spreadsim::process
