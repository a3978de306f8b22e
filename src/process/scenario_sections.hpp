#pragma once
// Scenario sections every kind of run shares: the material table, and small helpers of the
// readers (validation at a key, TOML arrays of vectors).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include <toml++/toml.h>

#include "core/config.hpp"
#include "dem/material.hpp"

namespace spreadsim::process {

// Throws ConfigError at `key` of `section` with `why` unless `ok`.
inline void require(bool ok, const ConfigSection& section, const std::string& key,
                    const std::string& why) {
  if (!ok) section.fail(key, why);
}

inline toml::array to_array(const Vec3& v) {
  return toml::array{v.x, v.y, v.z};
}

// A resolved scenario in the run folder: `scenario.toml` with a header line saying what it is.
void write_resolved_scenario(const std::filesystem::path& file, const toml::table& resolved);
// The same table as JSON, for metrics.json.
nlohmann::json to_json(const toml::table& table);
// A run of more steps could not end in any wall time (1e11 steps is a year at 3,000 steps/s),
// and near 9e18 the count would overflow: such a time step or duration is a mistake.
inline constexpr double kMaxSteps = 1e11;
// How often a run checks its state for values that are not finite (and a spreading run, for
// speeds above its limit).
inline constexpr std::int64_t guard_every_steps = 200;
// A run writing more frames than this fills a disk with pictures nobody opens one by one.
inline constexpr std::int64_t kMaxFrames = 100'000;

// Steps that cover `duration` (a last partial step counts as one); throws spreadsim::Error naming
// simulation.time_step_s when they exceed kMaxSteps.
std::int64_t steps_for(double duration, double time_step);
// Steps between frames written every `frames_every_s`; throws spreadsim::Error naming
// output.frames_every_s when a run of `total_steps` would write more than kMaxFrames.
std::int64_t steps_between_frames(double frames_every_s, double time_step,
                                  std::int64_t total_steps);

// The value at `key` times `unit` when the key is there; throws ConfigError unless positive.
std::optional<double> optional_positive(const ConfigSection& section, const std::string& key,
                                        double unit = 1.0);

// output.final_state_csv: a plain .csv file name in the run folder that none of the run's own
// files has (or `fallback`); throws ConfigError at the key otherwise.
std::string read_final_state_csv(const ConfigSection& output, const std::string& fallback);

// [material]: the contact law's parameters, defaults from the reference study (or `defaults`:
// a body's material defaults to the powder's).
// Surface energies scatter from particle to particle only in the powder's (read_powder_material).
dem::Material read_material(const ConfigSection& section, const dem::Material& defaults = {});
// The powder's [material], with its [material.surface_energy_scatter].
dem::Material read_powder_material(const ConfigSection& section);
toml::table material_table(const dem::Material& material);

}  // namespace spreadsim::process
