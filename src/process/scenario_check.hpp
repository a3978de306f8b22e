#pragma once
// What a run of a scenario would do, found without running it: every value read and resolved as
// the run does before its first step (the particle file or the powder drawn, the tool's STL read,
// the step, frame and memory checks), so that a mistake shows in a second, not after hours.
#include <cstdint>
#include <string>

#include "core/config.hpp"

namespace spreadsim::process {

struct ScenarioCheck {
  std::string kind;  // "spreading" or "explicit"
  std::string name;
  std::size_t particles = 0;
  std::int64_t steps = 0;
  double simulated_s = 0.0;
};

// Throws the error (spreadsim::Error or ConfigError) the run would throw before it starts.
ScenarioCheck check_scenario(ConfigDocument& document);

}  // namespace spreadsim::process
