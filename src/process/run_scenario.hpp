#pragma once
// Runs an explicit-particle scenario into a run folder: final state, frames, metrics, the
// resolved scenario. The folder appears only when the run is complete.
#include <filesystem>
#include <ostream>

#include <nlohmann/json.hpp>

#include "process/explicit_scenario.hpp"

namespace spreadsim::process {

struct RunOptions {
  std::filesystem::path out_dir;
  std::ostream* progress = nullptr;  // progress lines with ETA; null for silence
};

// The steps of a run, and between its frames and its thermo.csv rows (0: no frames); throws
// spreadsim::Error where the counts exceed what a run may do.
struct ExplicitRunPlan {
  std::int64_t steps = 0, frame_every = 0, thermo_every = 0;
};
ExplicitRunPlan plan_explicit_run(const ExplicitScenario& scenario);

// Returns the metrics that were written to metrics.json.
nlohmann::json run_explicit_scenario(const ExplicitScenario& scenario, const RunOptions& options);

// Metrics of a simulation state shared by every kind of run.
nlohmann::json state_metrics(const dem::Simulation& simulation);

}  // namespace spreadsim::process
