#pragma once
// A position trace of the roller: encoder samples (paper.tex, "exemplary voice coil motor encoder
// output and fitted sine curve"). Files are CSV with the columns time_s and position_um.
#include <filesystem>
#include <string>
#include <vector>

namespace spreadsim::actuator {

struct Trace {
  std::vector<double> time_s;
  std::vector<double> position_m;
};

// Reads time_s and position_um (other columns are ignored); time must increase at a steady rate
// (within 25 % of the mean interval), as a controller or oscilloscope samples it.
Trace read_trace(const std::filesystem::path& file);
// The same checks on samples held in memory; errors name `name` and the sample's index.
Trace trace_of(std::vector<double> time_s, std::vector<double> position_m, const std::string& name);
void write_trace(const std::filesystem::path& file, const Trace& trace);

}  // namespace spreadsim::actuator
