#pragma once
// Checkpoint files: the engine's whole dynamic state plus what the run around it needs to go on
// (the frames already written, the wall time spent). Written to a temporary name and renamed,
// so a crash while writing leaves the previous checkpoint intact.
#include <filesystem>
#include <vector>

#include "dem/simulation.hpp"

namespace spreadsim::io {

// The checkpoint a run's work folder (or a preparation folder) holds, and whether it holds one.
inline std::filesystem::path checkpoint_in(const std::filesystem::path& folder) { return folder / "checkpoint.bin"; }
inline bool has_checkpoint(const std::filesystem::path& folder) {
  return std::filesystem::is_regular_file(checkpoint_in(folder));
}

struct RunProgress {
  std::vector<double> frame_times;  // frames already on disk
  double wall_time_s = 0.0;         // spent before this checkpoint
};

void write_checkpoint(const std::filesystem::path& file, const dem::Simulation& simulation, const RunProgress& progress);
// Restores into a simulation built from the same scenario; throws spreadsim::Error for a file
// that is not a checkpoint, is truncated, or does not fit the scenario.
RunProgress read_checkpoint(const std::filesystem::path& file, dem::Simulation& simulation);

}  // namespace spreadsim::io
