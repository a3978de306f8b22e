#include "study/study_plan.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <optional>
#include <sstream>

#include "core/error.hpp"

namespace spreadsim::study {
namespace {

// The shortest text that reads back to `value`, always with a point or exponent (a TOML float).
std::string float_text(double value) {
  char number[32];
  const auto end = std::to_chars(number, number + sizeof number, value).ptr;
  std::string text(number, end);
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

// A TOML value as the text `--set` parses back to the same value.
std::string toml_text(const toml::node& node) {
  std::ostringstream text;
  if (const auto* s = node.as_string()) {
    text << toml::value<std::string>(s->get());
  } else if (const auto* a = node.as_array()) {
    text << *a;
  } else if (const auto* f = node.as_floating_point()) {
    text << float_text(f->get());
  } else if (const auto* i = node.as_integer()) {
    text << i->get();
  } else if (const auto* b = node.as_boolean()) {
    text << (b->get() ? "true" : "false");
  } else {
    throw Error("unsupported value type in a study");
  }
  return text.str();
}

std::vector<std::string> axis_values(const ConfigSection& axis, const toml::table& table) {
  std::vector<std::string> values;
  const bool listed = table.contains("values"), ranged = table.contains("range");
  if (listed == ranged)
    axis.fail("values", "an axis has either values = [...] or range = {start, stop, count}");
  if (listed) {
    const toml::array* array = axis.array("values");
    if (array->empty()) axis.fail("values", "expected a non-empty array");
    for (const auto& v : *array) values.push_back(toml_text(v));
    return values;
  }
  const ConfigSection range = axis.section("range");
  const double start = range.required_number("start"), stop = range.required_number("stop");
  const long count = range.required_integer("count", 2, static_cast<long>(kMaxStudyCases));
  for (long k = 0; k < count; ++k)
    values.push_back(float_text(start + (stop - start) * static_cast<double>(k) / (count - 1)));
  return values;
}

std::vector<Assignment> assignments_of(const ConfigSection& section, const toml::table* table) {
  std::vector<Assignment> out;
  if (!table) return out;
  for (const auto& [key, node] : *table) {
    if (node.is_table())
      section.fail(std::string(key.str()),
                   "write scenario keys dotted and quoted: \"kinematics.rpm\" = 500");
    out.emplace_back(std::string(key.str()), toml_text(node));
  }
  return out;
}

// Whether the plan gives `key` a value anywhere: an exclusion of any other key matches nothing.
bool sets_key(const StudyPlan& plan, const std::string& key) {
  const auto in = [&](const std::vector<Assignment>& assignments) {
    return std::any_of(assignments.begin(), assignments.end(),
                       [&](const Assignment& a) { return a.first == key; });
  };
  return in(plan.fixed) || std::any_of(plan.listed.begin(), plan.listed.end(), in) ||
         std::any_of(plan.axes.begin(), plan.axes.end(),
                     [&](const Axis& a) { return a.key == key; });
}

// Two TOML values of a study are the same when their texts are, or both are numbers of equal
// value (an exclusion written 500 matches the axis value 500.0).
bool same_value(const std::string& a, const std::string& b) {
  if (a == b) return true;
  const auto number = [](const std::string& text) -> std::optional<double> {
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
  };
  const auto x = number(a), y = number(b);
  return x && y && *x == *y;
}

}  // namespace

std::vector<std::string> StudyCase::assignments() const {
  std::vector<std::string> out;
  for (const auto& [key, value] : overrides) out.push_back(key + "=" + value);
  return out;
}

StudyPlan read_study(ConfigDocument& document) {
  ConfigSection root = document.root();
  StudyPlan plan;
  plan.name = root.string("name", std::filesystem::path(document.source_name()).stem().string());
  // The name is the default study folder's (runs/<name>): a plain file name, never a path.
  if (plan.name.empty() || plan.name == "." || plan.name == ".." ||
      plan.name.find('/') != std::string::npos)
    root.fail("name",
              "must be a plain folder name (no '/', not '.' or '..'), got '" + plan.name + "'");
  plan.base_scenario = root.existing_file("base");
  // [set] and [[exclude]] hold scenario keys, which are checked when the cases run.
  const ConfigSection set = root.section("set");
  plan.fixed = assignments_of(set, set.raw_table());
  for (const ConfigSection& axis : root.table_array("axis")) {
    Axis a;
    a.key = axis.string("key", "");
    if (a.key.empty())
      axis.fail("key", "an axis needs the scenario key it varies, e.g. key = \"kinematics.rpm\"");
    for (const Axis& earlier : plan.axes)
      if (earlier.key == a.key)
        axis.fail("key", "'" + a.key + "' is varied by an earlier axis already");
    a.values = axis_values(axis, *axis.raw_table());
    axis.mark_all_used();
    plan.axes.push_back(std::move(a));
  }
  for (const ConfigSection& listed : root.table_array("case")) {
    plan.listed.push_back(assignments_of(listed, listed.raw_table()));
    if (plan.listed.back().empty()) listed.fail("", "a [[case]] needs at least one scenario key");
    listed.mark_all_used();
  }
  for (const ConfigSection& exclude : root.table_array("exclude")) {
    plan.excludes.push_back(assignments_of(exclude, exclude.raw_table()));
    for (const auto& [key, value] : plan.excludes.back())
      if (!sets_key(plan, key))
        exclude.fail(key,
                     "no axis, [set] or [[case]] of the study sets this key, so the exclusion "
                     "would never match");
    exclude.mark_all_used();
  }
  std::size_t cases = std::max<std::size_t>(1, plan.listed.size());
  for (const Axis& axis : plan.axes) {
    if (cases > kMaxStudyCases / axis.values.size())
      root.fail("axis", "the study's cases would be more than " + std::to_string(kMaxStudyCases) +
                            "; split it into several studies");
    cases *= axis.values.size();
  }
  set.mark_all_used();
  document.reject_unknown_keys();
  return plan;
}

std::vector<StudyCase> expand(const StudyPlan& plan) {
  std::size_t product = 1;
  for (const auto& axis : plan.axes) product *= axis.values.size();
  const std::size_t listed = std::max<std::size_t>(1, plan.listed.size());
  const std::size_t total = listed * product;
  std::vector<StudyCase> cases;
  for (std::size_t index = 0; index < total; ++index) {
    StudyCase c;
    c.index = index;
    c.overrides = plan.fixed;
    if (!plan.listed.empty()) {
      const auto& own = plan.listed[index / product];
      c.overrides.insert(c.overrides.end(), own.begin(), own.end());
    }
    std::size_t rest = index % product, stride = product;
    for (const auto& axis : plan.axes) {
      stride /= axis.values.size();
      c.overrides.emplace_back(axis.key, axis.values[rest / stride]);
      rest %= stride;
    }
    const auto matches = [&](const std::vector<Assignment>& rule) {
      for (const auto& [key, value] : rule) {
        bool hit = false;
        for (const auto& [k, v] : c.overrides) hit |= k == key && same_value(v, value);
        if (!hit) return false;
      }
      return !rule.empty();
    };
    bool excluded = false;
    for (const auto& rule : plan.excludes) excluded |= matches(rule);
    if (excluded) continue;
    char name[32];
    std::snprintf(name, sizeof name, "case_%04zu", index);
    c.name = name;
    cases.push_back(std::move(c));
  }
  return cases;
}

ConfigDocument case_document(const StudyPlan& plan, const StudyCase& c) {
  ConfigDocument document = ConfigDocument::from_file(plan.base_scenario);
  for (const auto& assignment : c.assignments()) document.apply_override(assignment);
  return document;
}

}  // namespace spreadsim::study
