#include "process/scenario_check.hpp"

#include "process/explicit_scenario.hpp"
#include "process/run_scenario.hpp"
#include "process/scenario_sections.hpp"
#include "process/spreading_setup.hpp"

namespace spreadsim::process {

ScenarioCheck check_scenario(ConfigDocument& document) {
  if (is_spreading_scenario(document)) {
    const SpreadingScenario resolved =
        resolve_spreading_scenario(read_spreading_scenario(document));
    const double end = stage_times(resolved).end_s();
    return {"spreading", resolved.name, static_cast<std::size_t>(resolved.powder.particles),
            steps_for(end, *resolved.numerics.time_step_s), end};
  }
  const ExplicitScenario scenario = read_explicit_scenario(document);
  const ExplicitRunPlan plan = plan_explicit_run(scenario);
  return {"explicit", scenario.name, scenario.particles.size(), plan.steps, scenario.duration_s};
}

}  // namespace spreadsim::process
