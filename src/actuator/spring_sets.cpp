#include "actuator/spring_sets.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include "core/data_dir.hpp"
#include "core/error.hpp"

namespace spreadsim::actuator {
namespace {

constexpr double kGram = 1e-3, kMillimetre = 1e-3, kNewtonPerMillimetre = 1e3;

double positive(const ConfigSection& s, const std::string& key) {
  const double value = s.required_number(key);
  if (!(value > 0.0)) s.fail(key, "must be positive");
  return value;
}

double non_negative(const ConfigSection& s, const std::string& key, double fallback) {
  const double value = s.number(key, fallback);
  if (!(value >= 0.0)) s.fail(key, "must not be negative");
  return value;
}

bool is_column_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

SpringGroup read_group(const ConfigSection& s) {
  SpringGroup g;
  g.rate_n_m = positive(s, "rate_n_mm") * kNewtonPerMillimetre;
  g.parallel = static_cast<int>(s.integer("parallel", 1, 1, 1'000'000));
  return g;
}

// Defaults every set takes unless it states its own.
struct SetDefaults {
  double preload_m = 0.0;
  double damping_n_s_m = 0.0;
};

SpringSet read_set(const ConfigSection& s, const SetDefaults& defaults) {
  SpringSet set;
  set.name = s.string("name", "");
  if (!is_column_name(set.name))
    s.fail("name", "required; letters, digits, '_' or '-' only (it names CSV columns)");
  set.description = s.string("description", set.name);
  for (const auto& group : s.table_array("stack")) set.stack.push_back(read_group(group));
  set.preload_m = non_negative(s, "preload_mm", defaults.preload_m / kMillimetre) * kMillimetre;
  if (!set.stack.empty() && !(set.preload_m > 0.0))
    s.fail("preload_mm",
           "must be positive for a set with springs (both sides must stay compressed)");
  set.damping_n_s_m = non_negative(s, "damping_n_s_m", defaults.damping_n_s_m);
  return set;
}

VoiceCoilLimits read_motor(const ConfigSection& s) {
  VoiceCoilLimits motor;
  motor.continuous_force_n = positive(s, "continuous_force_n");
  motor.intermittent_force_n = positive(s, "intermittent_force_n");
  if (motor.intermittent_force_n < motor.continuous_force_n)
    s.fail("intermittent_force_n", "must not be below continuous_force_n");
  motor.stroke_m = positive(s, "stroke_mm") * kMillimetre;
  return motor;
}

}  // namespace

double side_stiffness_n_m(const std::vector<SpringGroup>& stack) {
  if (stack.empty()) return 0.0;
  double compliance_m_n = 0.0;
  for (const auto& g : stack) compliance_m_n += 1.0 / (g.parallel * g.rate_n_m);
  return 1.0 / compliance_m_n;
}

double total_stiffness_n_m(const SpringSet& set) {
  return 2.0 * side_stiffness_n_m(set.stack);
}

double preload_force_n(const SpringSet& set) {
  return side_stiffness_n_m(set.stack) * set.preload_m;
}

Oscillator oscillator_of(const ActuatorDesign& design, const SpringSet& set) {
  Oscillator o;
  o.moving_mass_kg = design.moving_mass_kg;
  o.stiffness_n_m = total_stiffness_n_m(set);
  o.damping_n_s_m = set.damping_n_s_m;
  // Past its pre-compression one side's stack would leave its seat and k_T would halve.
  o.amplitude_limit_m = 0.5 * design.motor.stroke_m;
  if (!set.stack.empty()) o.amplitude_limit_m = std::min(o.amplitude_limit_m, set.preload_m);
  return o;
}

ActuatorDesign read_actuator_design(ConfigDocument document) {
  const ConfigSection root = document.root();
  const ConfigSection oscillator = root.section("oscillator");
  ActuatorDesign design;
  design.source = document.source_name();
  design.moving_mass_kg = positive(oscillator, "moving_mass_g") * kGram;
  const SetDefaults defaults{non_negative(oscillator, "preload_mm", 0.0) * kMillimetre,
                             non_negative(oscillator, "damping_n_s_m", 0.0)};
  design.motor = read_motor(root.section("motor"));
  std::set<std::string> names;
  for (const auto& s : root.table_array("spring_sets")) {
    design.sets.push_back(read_set(s, defaults));
    if (!names.insert(design.sets.back().name).second) s.fail("name", "appears twice");
  }
  if (design.sets.empty()) root.fail("spring_sets", "at least one [[spring_sets]] is required");
  document.reject_unknown_keys();
  return design;
}

ActuatorDesign read_actuator_design(const std::filesystem::path& file) {
  return read_actuator_design(ConfigDocument::from_file(file));
}

const SpringSet* find_spring_set(const ActuatorDesign& design, const std::string& name) {
  const auto set = std::find_if(design.sets.begin(), design.sets.end(),
                                [&](const SpringSet& s) { return s.name == name; });
  return set == design.sets.end() ? nullptr : &*set;
}

std::filesystem::path default_spring_sets_file() {
  return data_dir() / "scenarios/actuator/spring_sets.toml";
}

}  // namespace spreadsim::actuator
