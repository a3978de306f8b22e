#pragma once
// A scenario document run afresh into its folder, a spreading process or explicit particles: how
// `spreadsim run` and the Python module start a run.
#include <filesystem>
#include <optional>
#include <ostream>

#include "core/config.hpp"
#include "process/run_spreading.hpp"
#include "process/spreading_scenario.hpp"

namespace spreadsim::process {

struct DocumentRunOptions {
  std::filesystem::path out;         // empty: runs/<scenario name> (-preparation for one)
  std::ostream* progress = nullptr;  // the start line and progress lines; null for silence
  bool overwrite = false;            // replace a finished run (or anything else) at `out`
  std::optional<double> pause_at_s;  // spreading: a checkpoint at this time, then stop
  bool preparation_only = false;     // spreading: prepare the powder only
  std::optional<std::filesystem::path> from_preparation;  // spreading: start from this
};

// The line a spreading run starts with: its scenario, particles, kinematic, threads and folder.
void say_start(std::ostream& out, const SpreadingScenario& scenario,
               const std::filesystem::path& folder);

// A fresh run never takes the place of what is there unless told to: a finished run (or anything
// else) at `out` needs `overwrite`, and an unfinished run's checkpoint is never thrown away.
// Throws spreadsim::Error for that, for what cannot be run (and the spreading options given to an
// explicit scenario), RunFailed when the run goes unstable. An explicit run's outcome is always
// finished.
SpreadingOutcome run_document(ConfigDocument& document, const DocumentRunOptions& options);

}  // namespace spreadsim::process
