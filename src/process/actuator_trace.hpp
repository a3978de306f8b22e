#pragma once
// actuator.csv: the driven roller at every sample of its controller (time_s, position_um as
// `spreadsim actuator fit` reads an encoder trace, target_um, drive_force_n and powder_load_n,
// the particles' load scaled to the roller's length), and what the roller achieved: its
// amplitude fitted over the tool's pass over the analysis window, against the target and the
// amplitude the same drive gives the roller without powder.
#include <cstdint>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "dem/simulation.hpp"
#include "io/series_file.hpp"
#include "process/actuator_drive.hpp"

namespace spreadsim::process {

class ActuatorTrace {
 public:
  // A new trace, or (with `resume_time_s`) the one a checkpoint at that time continues.
  ActuatorTrace(ActuatorDrive drive, std::size_t body, const std::filesystem::path& file,
                const dem::Simulation& simulation, std::optional<double> resume_time_s);

  // A row for each controller sample taken since the last call.
  void record(const dem::Simulation& simulation);

  // Reads the trace back; fits the motion between the two times (empty metrics when they hold
  // fewer than two periods).
  nlohmann::json report(double from_s, double to_s) const;

 private:
  ActuatorDrive drive_;
  std::size_t body_;
  std::filesystem::path file_;
  io::SeriesFile series_;
  std::int64_t samples_ = 0;
};

}  // namespace spreadsim::process
