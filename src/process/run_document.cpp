#include "process/run_document.hpp"

#include <omp.h>

#include "core/error.hpp"
#include "core/format.hpp"
#include "io/checkpoint.hpp"
#include "process/explicit_scenario.hpp"
#include "process/run_scenario.hpp"
#include "process/spreading_scenario.hpp"

namespace spreadsim::process {
namespace {

// A fresh run never takes the place of what is there unless told to: a finished run (or anything
// else) at `out` needs `overwrite`, and an unfinished run's checkpoint is never thrown away.
void refuse_to_replace(const std::filesystem::path& out, bool overwrite) {
  const std::filesystem::path partial = out.string() + ".partial";
  if (io::has_checkpoint(partial))
    throw Error(partial.string() +
                " holds an unfinished run: continue it with `spreadsim run --restart " +
                partial.string() + "`, or remove that folder to start afresh");
  if (std::filesystem::exists(out) && !overwrite)
    throw Error(out.string() + " exists: name another --out, or give --overwrite to replace it");
}

SpreadingOutcome run_spreading_document(ConfigDocument& document,
                                        const DocumentRunOptions& options) {
  const SpreadingScenario scenario = read_spreading_scenario(document);
  const std::filesystem::path out =
      options.out.empty() ? std::filesystem::path("runs/" + scenario.name +
                                                  (options.preparation_only ? "-preparation" : ""))
                          : options.out;
  refuse_to_replace(out, options.overwrite);
  SpreadingRunOptions run;
  run.out_dir = out;
  run.progress = options.progress;
  run.pause_at_s = options.pause_at_s;
  run.preparation_only = options.preparation_only;
  run.from_preparation = options.from_preparation;
  if (options.progress) say_start(*options.progress, scenario, out);
  return run_spreading(scenario, run);
}

SpreadingOutcome run_explicit_document(ConfigDocument& document,
                                       const DocumentRunOptions& options) {
  if (options.pause_at_s || options.preparation_only || options.from_preparation)
    throw Error("--pause-at-s, --from-preparation and prepare need a spreading scenario");
  const ExplicitScenario scenario = read_explicit_scenario(document);
  const std::filesystem::path out =
      options.out.empty() ? std::filesystem::path("runs/" + scenario.name) : options.out;
  refuse_to_replace(out, options.overwrite);
  if (options.progress)
    *options.progress << "spreadsim run: " << document.source_name() << " ("
                      << scenario.particles.size() << " particles, " << omp_get_max_threads()
                      << " threads) -> " << out.string() << "\n";
  SpreadingOutcome outcome;
  outcome.metrics = run_explicit_scenario(scenario, {out, options.progress});
  outcome.finished = true;
  outcome.explicit_particles = true;
  outcome.folder = out;
  return outcome;
}

}  // namespace

void say_start(std::ostream& out, const SpreadingScenario& scenario,
               const std::filesystem::path& folder) {
  out << "spreadsim run: " << scenario.source.string() << " (" << scenario.powder.particles
      << " particles, " << to_string(scenario.kinematics.type) << ", " << omp_get_max_threads()
      << " threads) -> " << folder.string() << "\n";
}

SpreadingOutcome run_document(ConfigDocument& document, const DocumentRunOptions& options) {
  if (options.pause_at_s && !(*options.pause_at_s > 0.0))
    throw Error("--pause-at-s must be positive, got " + format_number(*options.pause_at_s));
  return is_spreading_scenario(document) ? run_spreading_document(document, options)
                                         : run_explicit_document(document, options);
}

}  // namespace spreadsim::process
