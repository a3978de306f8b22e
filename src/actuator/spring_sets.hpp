#pragma once
// The actuator as designed: moving mass, voice-coil limits and the spring sets explored
// (paper.tex, "Mechanized Spreading Testbed": pre-loaded springs on both sides of the roller,
// combined so that the natural frequency sits near the target). Read from a TOML file; see
// scenarios/actuator/spring_sets.toml.
#include <filesystem>
#include <string>
#include <vector>

#include "actuator/oscillator.hpp"
#include "core/config.hpp"

namespace spreadsim::actuator {

// Springs of one rate acting in parallel.
struct SpringGroup {
  double rate_n_m = 0.0;  // one spring
  int parallel = 1;
};

// The same stack sits on each side of the roller; a stack is a chain of groups in series.
// Both sides are pre-compressed, so both push on the roller throughout the stroke and
// k_T = 2 k_side; an empty stack is the roller without springs.
struct SpringSet {
  std::string name;         // letters, digits, '_' and '-': it names CSV columns
  std::string description;  // for legends
  std::vector<SpringGroup> stack;
  double preload_m = 0.0;  // compression of each side at rest
  double damping_n_s_m = 0.0;
};

struct VoiceCoilLimits {
  double continuous_force_n = 0.0;
  double intermittent_force_n = 0.0;
  double stroke_m = 0.0;
};

struct ActuatorDesign {
  std::string source;  // the file it was read from
  double moving_mass_kg = 0.0;
  VoiceCoilLimits motor;
  std::vector<SpringSet> sets;
};

// Series chain of parallel groups: 1/k = sum over groups of 1/(n k_spring); 0 for no springs.
double side_stiffness_n_m(const std::vector<SpringGroup>& stack);
double total_stiffness_n_m(const SpringSet& set);
// Force each side's stack presses on the roller at rest.
double preload_force_n(const SpringSet& set);
Oscillator oscillator_of(const ActuatorDesign& design, const SpringSet& set);
// The set of that name, or null.
const SpringSet* find_spring_set(const ActuatorDesign& design, const std::string& name);

// Reads [oscillator], [motor] and [[spring_sets]]; errors name file, line and key, and unknown
// keys are rejected.
ActuatorDesign read_actuator_design(ConfigDocument document);
ActuatorDesign read_actuator_design(const std::filesystem::path& file);

// The testbed's spring sets as shipped: scenarios/actuator/spring_sets.toml.
std::filesystem::path default_spring_sets_file();

}  // namespace spreadsim::actuator
