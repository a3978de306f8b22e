// The key reference: every key the readers ask for is explained, every explanation is of a key
// they ask for, the defaults are those the readers apply, and docs/reference/keys.md is the
// command's output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/config.hpp"
#include "core/error.hpp"
#include "keys/key_reference.hpp"
#include "process/spreading_scenario.hpp"
#include "spreadsim/build_info.hpp"

namespace spreadsim::keys {
namespace {

const KeyReference& reference() {
  static const KeyReference r = key_reference();
  return r;
}

const KeyEntry& entry(const std::string& document, const std::string& key) {
  const auto& e = reference().entries;
  const auto it = std::find_if(e.begin(), e.end(), [&](const KeyEntry& x) {
    return x.document == document && x.read.key == key;
  });
  if (it == e.end()) throw Error(document + ": " + key + " not in the reference");
  return *it;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  return text;
}

TEST(KeyReference, EveryKeyTheReadersAskForIsExplainedAndEveryExplanationIsRead) {
  EXPECT_TRUE(reference().unexplained.empty()) << "explain in src/keys/key_meanings.cpp:\n"
                                               << joined(reference().unexplained);
  EXPECT_TRUE(reference().unused_meanings.empty()) << "no reader asks for:\n"
                                                   << joined(reference().unused_meanings);
  EXPECT_GT(reference().entries.size(), 120u);
  // Keys of one branch only are there too: each tool shape's, a range axis', a spring stack's.
  EXPECT_EQ(entry("scenario", "tool.stl_file").read.type, "file");
  EXPECT_EQ(entry("scenario", "tool.thickness_mm").unit, "mm");
  EXPECT_EQ(entry("study", "axis[].range.count").read.allowed, "from 2 to 100000");
  EXPECT_EQ(entry("spring-sets", "spring_sets[].stack[].rate_n_mm").shown_default, "required");
}

// Whether a value the reference shows (TOML text) is the value a resolved scenario holds: the
// same to a few units in the last place (the reader's default 23.4e-6 m is 23.400000000000002 um).
bool same_scalar(const toml::node& a, const toml::node& b) {
  if (a.is_number() && b.is_number()) {
    const double x = *a.value<double>(), y = *b.value<double>();
    return std::abs(x - y) <= 1e-14 * std::max(std::abs(x), std::abs(y));
  }
  if (a.is_string() && b.is_string()) return *a.value<std::string>() == *b.value<std::string>();
  if (a.is_boolean() && b.is_boolean()) return *a.value<bool>() == *b.value<bool>();
  return false;
}

bool same_value(const std::string& shown, const toml::node& held) {
  const toml::table parsed = toml::parse("value = " + shown);
  const toml::node& value = *parsed.get("value");
  if (!value.is_array() || !held.is_array()) return same_scalar(value, held);
  const auto &a = *value.as_array(), &b = *held.as_array();
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_scalar(*a.get(i), *b.get(i))) return false;
  return true;
}

toml::table resolved(const std::string& text) {
  ConfigDocument document = ConfigDocument::from_string(text, "probe");
  return process::scenario_table(process::read_spreading_scenario(document));
}

TEST(KeyReference, DefaultsAreTheValuesTheReaderApplies) {
  // Spreading scenarios with nothing but their tool's shape (or the actuator's drive, or a
  // second layer and scattered surface energies), resolved: every default the reference shows as
  // a value is the value the scenario then holds.
  const std::vector<toml::table> probes{
      resolved("[spreading]"), resolved("[spreading]\n[tool]\ntype = 'blade'"),
      resolved("[spreading]\n[kinematics]\ntype = 'transverse_oscillation'\n"
               "amplitude_mm = 0.087\nfrequency_hz = 477\n[kinematics.actuator]\n"),
      resolved("[spreading]\nlayers = 2\n[material.surface_energy_scatter]\n"
               "distribution = 'lognormal'")};
  int compared = 0;
  for (const KeyEntry& e : reference().entries) {
    if (e.document != "scenario" || e.read.fallback.empty() || e.shown_default != e.read.fallback)
      continue;
    if (e.read.key.find("[]") != std::string::npos) continue;  // a table of an array: none here
    // The last probe holds its own layer count, not the default.
    const bool layer_count = e.read.key == "spreading.layers";
    const toml::node* held = nullptr;
    for (std::size_t k = 0; k < probes.size() && !held; ++k)
      if (!(layer_count && k + 1 == probes.size())) held = probes[k].at_path(e.read.key).node();
    if (!held) {
      EXPECT_TRUE(e.read.key == "tool.stl_unit_m" || layer_count)
          << e.read.key << ": not in the resolved scenarios";
      continue;
    }
    EXPECT_TRUE(same_value(e.read.fallback, *held)) << e.read.key << ": shown " << e.read.fallback;
    ++compared;
  }
  EXPECT_GT(compared, 40);
  EXPECT_EQ(entry("scenario", "powder.particles").shown_default, "42000");
  EXPECT_EQ(entry("scenario", "powder.particles").read.allowed, "from 1 to 99999999");
  EXPECT_EQ(entry("scenario", "substrate.friction").shown_default, "material.friction");
  EXPECT_EQ(entry("explicit", "simulation.duration_s").shown_default, "required");
  EXPECT_NE(entry("scenario", "tool.type").read.allowed.find("\"stl\""), std::string::npos);
}

TEST(KeyReference, UnitsComeFromTheKeysNames) {
  EXPECT_EQ(unit_of("geometry.width_mm"), "mm");
  EXPECT_EQ(unit_of("spreading.traverse_velocity_mm_s"), "mm/s");
  EXPECT_EQ(unit_of("oscillator.damping_n_s_m"), "N s/m");
  EXPECT_EQ(unit_of("material.normal_stiffness_n_m"), "N/m");
  EXPECT_EQ(unit_of("kinematics.rpm"), "rpm");
  EXPECT_EQ(unit_of("material.friction"), "");
  EXPECT_EQ(unit_of("walls[].normal"), "");
}

TEST(KeyReference, TheKeysPageIsTheCommandsOutput) {
  const auto page =
      std::filesystem::path(build_info::source_dir) / "docs" / "reference" / "keys.md";
  std::ifstream in(page);
  ASSERT_TRUE(in) << page;
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), markdown(reference()))
      << "regenerate it: spreadsim keys > docs/reference/keys.md";
}

TEST(KeyReference, OneSectionIsOneKindOfFileOrOneTableAndAnUnknownOneIsNamed) {
  const std::string tool = markdown(reference(), "tool");
  EXPECT_NE(tool.find("### `[tool]`"), std::string::npos);
  EXPECT_NE(tool.find("`stl_file`"), std::string::npos);
  EXPECT_EQ(tool.find("[powder]"), std::string::npos);
  const std::string material = markdown(reference(), "material");  // in both kinds of scenario
  EXPECT_NE(material.find("## Spreading scenarios"), std::string::npos);
  EXPECT_NE(material.find("## Explicit-particle scenarios"), std::string::npos);
  const std::string study = markdown(reference(), "study");
  EXPECT_NE(study.find("### `[[axis]]`"), std::string::npos);
  EXPECT_NE(study.find("### `[axis.range]`"), std::string::npos);
  try {
    markdown(reference(), "tools");
    FAIL() << "an unknown section was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'tools'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(" tool,"), std::string::npos);
  }
}

}  // namespace
}  // namespace spreadsim::keys
