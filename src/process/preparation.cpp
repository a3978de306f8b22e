#include "process/preparation.hpp"

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.hpp"
#include "core/fnv_hash.hpp"
#include "io/checkpoint.hpp"
#include "process/spreading_setup.hpp"

namespace spreadsim::process {
namespace {

namespace fs = std::filesystem;

// Keys of the resolved scenario that act only from the spread stage on (or not on the state).
const std::map<std::string, std::vector<std::string>> spread_only_keys{
    {"spreading",
     {"traverse_velocity_mm_s", "relax_s", "tool_stop_x_mm", "layer_thickness_um",
      "return_velocity_mm_s"}},
    {"simulation", {"max_particle_speed_m_s"}},
};
const char* const spread_only_sections[] = {"kinematics", "analysis", "output"};

std::string text_of(const toml::table& table) {
  std::ostringstream text;
  text << table;
  return text.str();
}

// dotted key -> value as TOML text, for comparing two tables key by key.
void flatten(const toml::table& table, const std::string& prefix,
             std::map<std::string, std::string>& out) {
  for (const auto& [key, node] : table) {
    const std::string name = prefix + std::string(key.str());
    if (const auto* sub = node.as_table()) {
      flatten(*sub, name + ".", out);
      continue;
    }
    if (const auto* number = node.as_floating_point()) {
      char shortest[32];
      const auto end = std::to_chars(shortest, shortest + sizeof shortest, number->get()).ptr;
      out[name] = std::string(shortest, end);
      continue;
    }
    std::ostringstream value;
    node.visit([&](const auto& v) { value << v; });
    out[name] = value.str();
  }
}

std::string differences(const toml::table& here, const toml::table& there) {
  std::map<std::string, std::string> a, b;
  flatten(here, "", a);
  flatten(there, "", b);
  for (const auto& [key, value] : b) a.try_emplace(key, "(absent)");
  std::string listed;
  int count = 0;
  for (const auto& [key, value] : a) {
    const auto it = b.find(key);
    const std::string other = it == b.end() ? "(absent)" : it->second;
    if (value == other) continue;
    if (++count > 4) {
      listed += ", ...";
      break;
    }
    listed += (listed.empty() ? "" : ", ") + key + " = " + value + " here, " + other + " there";
  }
  return listed;
}

}  // namespace

toml::table preparation_table(const SpreadingScenario& resolved) {
  toml::table table = scenario_table(resolved);
  for (const char* section : spread_only_sections) table.erase(section);
  for (const auto& [section, keys] : spread_only_keys)
    if (auto* sub = table[section].as_table())
      for (const auto& key : keys) sub->erase(key);
  return table;
}

void write_preparation_table(const fs::path& file, const SpreadingScenario& resolved) {
  std::ofstream out(file);
  out << "# The keys this prepared state depends on (spreadsim run --from-preparation checks "
         "them).\n"
      << text_of(preparation_table(resolved)) << "\n";
  if (!out) throw Error(file.string() + ": write failed");
}

std::string preparation_id(const SpreadingScenario& scenario) {
  char id[17];
  std::snprintf(
      id, sizeof id, "%016llx",
      static_cast<unsigned long long>(preparation_key(resolve_spreading_scenario(scenario))));
  return std::string(id, 12);
}

std::uint64_t preparation_key(const SpreadingScenario& resolved) {
  return fnv1a_64(text_of(preparation_table(resolved)));
}

std::uint64_t scenario_key(const SpreadingScenario& resolved) {
  return fnv1a_64(text_of(scenario_table(resolved)));
}

void check_preparation_fits(const fs::path& folder, const SpreadingScenario& resolved) {
  const fs::path file = folder / preparation_file;
  if (folder.filename().string().ends_with(".partial") ||
      (folder.filename().empty() && folder.parent_path().string().ends_with(".partial")))
    throw Error(folder.string() +
                ": an unfinished preparation; finish it first with spreadsim run --restart " +
                folder.string());
  if (!fs::is_regular_file(file) || !io::has_checkpoint(folder))
    throw Error(folder.string() + ": not a finished preparation (it needs " + preparation_file +
                " and checkpoint.bin; make one with `spreadsim prepare`)");
  toml::table stored;
  try {
    stored = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw Error(file.string() + ": " + std::string(e.description()));
  }
  const toml::table wanted = preparation_table(resolved);
  if (text_of(stored) == text_of(wanted)) return;
  throw Error("the scenario's preparation differs from the one in " + folder.string() + ": " +
              differences(wanted, stored) +
              " (only the kinematics, the traverse velocity, tool_stop_x_mm, relax_s, analysis and "
              "output may differ)");
}

}  // namespace spreadsim::process
