// `spreadsim kinematics equivalent` reproduces the study's table of equivalent frequencies
// (data/reference/oscillation_equivalence.csv) to 0.5 %, from both amplitudes it names.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "spreadsim/build_info.hpp"

namespace {

std::string run_equivalent(double rpm, const std::string& amplitude) {
  const std::string command = std::string(SPREADSIM_BINARY) + " kinematics equivalent --rpm " +
                              std::to_string(rpm) + " --diameter-mm 10 " + amplitude;
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  char buffer[256];
  while (pipe && fgets(buffer, sizeof buffer, pipe)) out += buffer;
  if (pipe) pclose(pipe);
  return out;
}

double frequency_in(const std::string& out, const std::string& label) {
  const auto at = out.find(label);
  if (at == std::string::npos) return -1.0;
  const auto f = out.find("frequency ", at);
  return std::stod(out.substr(f + 10));
}

TEST(KinematicsCli, ReproducesTheStudysEquivalenceTable) {
  std::ifstream table(std::string(spreadsim::build_info::reference_dir) +
                      "/oscillation_equivalence.csv");
  ASSERT_TRUE(table) << "data/reference/oscillation_equivalence.csv not found";
  std::string line;
  int rows = 0;
  while (std::getline(table, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("equivalent_rpm", 0) == 0) continue;
    double rpm = 0, hz = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf", &rpm, &hz), 2) << line;
    const std::string out = run_equivalent(rpm, "--amplitude-deg 1 --amplitude-mm 0.087");
    EXPECT_NEAR(frequency_in(out, "angular oscillation"), hz, 0.005 * hz) << out;
    EXPECT_NEAR(frequency_in(out, "transverse oscillation"), hz, 0.005 * hz) << out;
    ++rows;
  }
  EXPECT_EQ(rows, 7);
}

}  // namespace
