#pragma once
// A parameter study: a base scenario, keys set for every case, axes whose values multiply into
// cases, and exclusions. Values are kept as TOML text so that any scenario key can be swept and
// each case is the base scenario with `--set key=value` overrides.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/config.hpp"

namespace spreadsim::study {

using Assignment = std::pair<std::string, std::string>;  // dotted key, TOML value

struct Axis {
  std::string key;
  std::vector<std::string> values;  // TOML values
};

struct StudyPlan {
  std::string name;
  std::filesystem::path base_scenario;
  std::vector<Assignment> fixed;  // [set]
  // [[case]]: cases named one by one, each with its keys; the axes multiply each of them.
  std::vector<std::vector<Assignment>> listed;
  std::vector<Axis> axes;  // [[axis]], the first varies slowest
  std::vector<std::vector<Assignment>>
      excludes;  // [[exclude]]: a case matching all of one is dropped
};

struct StudyCase {
  std::size_t index = 0;              // position in the full product, stable when exclusions change
  std::string name;                   // case_0007
  std::vector<Assignment> overrides;  // fixed keys, the listed case's, then one value per axis
  // `key=value` strings for ConfigDocument::apply_override.
  std::vector<std::string> assignments() const;
};

// The most cases a study may have (listed cases times the axes' values): more is refused.
inline constexpr std::size_t kMaxStudyCases = 100000;

// Reads study.toml; errors name file, line and key. Axes give `values = [...]` or
// `range = {start, stop, count}` (count evenly spaced numbers, both ends included). A study of
// cases that are no product of axes lists them: `[[case]]` tables of dotted keys.
StudyPlan read_study(ConfigDocument& document);

// The cases of the plan in axis order, exclusions dropped.
std::vector<StudyCase> expand(const StudyPlan& plan);

// The scenario a case runs: the base scenario with the case's overrides applied.
ConfigDocument case_document(const StudyPlan& plan, const StudyCase& c);

}  // namespace spreadsim::study
