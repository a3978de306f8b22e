#pragma once
// Checkpoint files: the engine's whole dynamic state plus what the run around it needs to go on
// (the frames already written, the wall time spent). Written to a temporary name and renamed,
// so a crash while writing leaves the previous checkpoint intact.
//
// A checkpoint carries its format version, the length and CRC-32 of its payload, and the key of
// the scenario values its state depends on, so that a restart refuses a damaged file and a
// scenario edited since the checkpoint was written instead of continuing a different run.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dem/simulation.hpp"

namespace spreadsim::io {

// The checkpoint a run's work folder (or a preparation folder) holds, and whether it holds one.
inline std::filesystem::path checkpoint_in(const std::filesystem::path& folder) {
  return folder / "checkpoint.bin";
}
inline bool has_checkpoint(const std::filesystem::path& folder) {
  return std::filesystem::is_regular_file(checkpoint_in(folder));
}

struct RunProgress {
  std::vector<double> frame_times;  // frames already on disk
  double wall_time_s = 0.0;         // spent before this checkpoint
  bool verified = true;             // false for a file of the first format, which has no checksum
};

// The fingerprint of the values a state depends on, and the file they were read from (for errors).
struct StateKey {
  std::uint64_t value = 0;
  std::string source;
};

void write_checkpoint(const std::filesystem::path& file, const dem::Simulation& simulation,
                      const RunProgress& progress, const StateKey& key);
// Restores into a simulation built from the same scenario; throws spreadsim::Error for a file
// that is not a checkpoint, is truncated or damaged, was written for another key, or does not fit
// the scenario.
RunProgress read_checkpoint(const std::filesystem::path& file, dem::Simulation& simulation,
                            const StateKey& key);

}  // namespace spreadsim::io
