#pragma once
// A prepared powder: the state of a spreading run at the end of its preparation (fill, settle and
// lift), which depends on powder, material, bed, tool and numerics but not on the kinematic, the
// traverse, the relax or the analysis. Cases that differ only in those start from one prepared
// state instead of preparing their own: the same run, bit for bit, at the same thread count.
//
// A preparation folder holds `checkpoint.bin` (the engine's state after the last step before the
// spread stage begins), `preparation.toml` (the keys it depends on, resolved), the resolved
// `scenario.toml` of the run that made it and its `log.txt`.
#include <cstdint>
#include <filesystem>
#include <string>

#include <toml++/toml.h>

#include "process/spreading_scenario.hpp"

namespace spreadsim::process {

inline constexpr const char* preparation_file = "preparation.toml";

// The resolved scenario's keys that the prepared state depends on (every other key is left out).
toml::table preparation_table(const SpreadingScenario& resolved);

// Writes preparation_table(resolved) to `file`.
void write_preparation_table(const std::filesystem::path& file, const SpreadingScenario& resolved);

// A short name for the preparation of a scenario (resolved or not): equal for scenarios whose
// preparation tables are equal.
std::string preparation_id(const SpreadingScenario& scenario);

// The fingerprint a checkpoint carries of the values its state depends on: a preparation's of
// its preparation keys (so any case that shares them may start from it), a run's of the whole
// resolved scenario.
std::uint64_t preparation_key(const SpreadingScenario& resolved);
std::uint64_t scenario_key(const SpreadingScenario& resolved);

// Throws spreadsim::Error, naming up to a few keys that differ and both values, unless the
// folder holds a finished preparation of the resolved scenario's preparation keys.
void check_preparation_fits(const std::filesystem::path& folder, const SpreadingScenario& resolved);

}  // namespace spreadsim::process
