// Scenario regression: the shipped drop demo must reproduce its expected metrics
// (scenarios/drop_demo/expected_metrics.json) within the stated tolerances.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "core/csv_table.hpp"
#include "process/explicit_scenario.hpp"
#include "process/run_scenario.hpp"
#include "spreadsim/build_info.hpp"

namespace spreadsim::process {
namespace {

TEST(ScenarioRegression, DropDemoSettlesToItsExpectedDeposit) {
  const std::filesystem::path folder =
      std::filesystem::path(build_info::source_dir) / "scenarios" / "drop_demo";
  ConfigDocument document = ConfigDocument::from_file(folder / "drop_demo.toml");
  document.apply_override("output.frames_every_s=1.0");  // one frame is enough here
  const ExplicitScenario scenario = read_explicit_scenario(document);
  const auto out = std::filesystem::temp_directory_path() /
                   ("spreadsim_regression_" + std::to_string(::getpid()));
  const nlohmann::json metrics = run_explicit_scenario(scenario, {out, nullptr});
  const CsvTable thermo = CsvTable::read(out / "thermo.csv");
  std::filesystem::remove_all(out);
  // Its time series: about 500 rows from the start to the state metrics.json describes.
  ASSERT_GE(thermo.row_count(), 500u);
  ASSERT_LE(thermo.row_count(), 510u);
  const auto time = thermo.numbers("time_s"), kinetic = thermo.numbers("kinetic_energy_j");
  EXPECT_EQ(time.front(), 0.0);
  EXPECT_EQ(thermo.numbers("contacts").front(), 0.0);  // the particles start apart
  EXPECT_NEAR(time.back(), metrics["simulated_time_s"].get<double>(), 1e-8 * time.back());
  EXPECT_NEAR(kinetic.back(), metrics["kinetic_energy_j"].get<double>(), 1e-8 * kinetic.back());
  EXPECT_EQ(thermo.numbers("contacts").back(), metrics["touching_pairs"].get<double>());
  EXPECT_TRUE(std::is_sorted(time.begin(), time.end()));
  EXPECT_LT(kinetic.back(), 1e-3 * kinetic.front());  // the deposit has come to rest

  const nlohmann::json expected =
      nlohmann::json::parse(std::ifstream(folder / "expected_metrics.json"));
  EXPECT_EQ(metrics["particles"], expected["particles"]);
  EXPECT_EQ(metrics["particles_outside_domain"], expected["particles_outside_domain"]);
  EXPECT_LT(metrics["kinetic_energy_j"].get<double>(),
            expected["kinetic_energy_j"]["max"].get<double>());
  for (const char* key : {"centre_height_mean_m", "top_height_max_m"}) {
    const double value = expected[key]["value"], tolerance = expected[key]["relative_tolerance"];
    EXPECT_NEAR(metrics[key].get<double>(), value, tolerance * value) << key;
  }
}

}  // namespace
}  // namespace spreadsim::process
