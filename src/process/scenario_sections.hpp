#pragma once
// Scenario sections every kind of run shares: the material table, and small helpers of the
// readers (validation at a key, TOML arrays of vectors).
#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include <toml++/toml.h>

#include "core/config.hpp"
#include "dem/material.hpp"

namespace spreadsim::process {

// Throws ConfigError at `key` of `section` with `why` unless `ok`.
inline void require(bool ok, const ConfigSection& section, const std::string& key, const std::string& why) {
  if (!ok) section.fail(key, why);
}

inline toml::array to_array(const Vec3& v) { return toml::array{v.x, v.y, v.z}; }

// A resolved scenario in the run folder: `scenario.toml` with a header line saying what it is.
void write_resolved_scenario(const std::filesystem::path& file, const toml::table& resolved);
// The same table as JSON, for metrics.json.
nlohmann::json to_json(const toml::table& table);
// Steps that cover `duration` (a last partial step counts as one).
std::int64_t steps_for(double duration, double time_step);

// [material]: the contact law's parameters, defaults from the reference study.
dem::Material read_material(const ConfigSection& section);
toml::table material_table(const dem::Material& material);

}  // namespace spreadsim::process
