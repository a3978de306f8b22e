#pragma once
// thermo.csv: a run's time series, as LAMMPS' thermo output gives one, a row every so many steps:
// time, stage, particle and contact counts, kinetic energy of translation and rotation, the
// largest speed, neighbour-list builds, and for each body (tool, piston, ...) the force and
// torque the particles put on it and where its reference point is.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dem/simulation.hpp"
#include "io/series_file.hpp"

namespace spreadsim::io {

// The header row for a run with these bodies (docs name each column).
std::string thermo_header(const std::vector<dem::MeshWall>& bodies);

class ThermoLog {
 public:
  // A new thermo.csv at `file`, with its header.
  static ThermoLog start(const std::filesystem::path& file,
                         const std::vector<dem::MeshWall>& bodies);
  // Continues `file` from a checkpoint at `time_s`: its rows after that time are dropped, as the
  // run writes them again. A file that is missing or has another header starts afresh.
  static ThermoLog resume(const std::filesystem::path& file,
                          const std::vector<dem::MeshWall>& bodies, double time_s);

  // Appends the row of the simulation's present state.
  void write(const dem::Simulation& simulation, const std::string& stage);

 private:
  explicit ThermoLog(SeriesFile file) : file_(std::move(file)) {}
  SeriesFile file_;
};

// Steps between rows: every `every_s`, or, without it, about 500 rows over `total_steps`.
std::int64_t thermo_every_steps(const std::optional<double>& every_s, double time_step,
                                std::int64_t total_steps);

}  // namespace spreadsim::io
