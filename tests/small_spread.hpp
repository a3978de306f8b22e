#pragma once
// The mini spread (tests/data/spreading_mini.toml) cut to 300 particles on a shorter bed: about
// 2 s at one thread, for tests of what happens around a spreading run.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "process/spreading_scenario.hpp"
#include "spreadsim/build_info.hpp"

namespace spreadsim::test {

inline const std::filesystem::path mini_spread_file =
    std::filesystem::path(build_info::source_dir) / "tests" / "data" / "spreading_mini.toml";

inline process::SpreadingScenario small_spread(const std::vector<std::string>& overrides = {}) {
  ConfigDocument document = ConfigDocument::from_file(mini_spread_file);
  for (const char* assignment : {"powder.particles=300", "geometry.reservoir_length_mm=0.7",
                                 "geometry.bed_length_mm=0.5", "analysis.window_start_mm=0.1",
                                 "analysis.window_length_mm=0.3", "output.frames_every_s=0.01"})
    document.apply_override(assignment);
  for (const auto& assignment : overrides) document.apply_override(assignment);
  return process::read_spreading_scenario(document);
}

inline std::string text_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace spreadsim::test
