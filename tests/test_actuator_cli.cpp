// `spreadsim actuator` end to end with the shipped spring sets: the files each command writes,
// their key numbers, a sampled trace fitted back, the batch table, and clear failures.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "core/csv_table.hpp"

namespace spreadsim::actuator {
namespace {

namespace fs = std::filesystem;

class ActuatorCli : public test::CliTest {
 protected:
  int run(const std::string& arguments) const { return CliTest::run("actuator " + arguments); }
  nlohmann::json json_of(const fs::path& file) const {
    return nlohmann::json::parse(std::ifstream(file));
  }
};

TEST_F(ActuatorCli, ForceWritesTheSweepAndTheSetsOfTheExample) {
  const fs::path out = dir_ / "force";
  ASSERT_EQ(run("force --no-plots --step-hz 10 --out " + out.string()), 0) << stderr_text();
  const auto j = json_of(out / "spring_sets.json");
  EXPECT_EQ(j["amplitude_um"], 50.0);
  ASSERT_EQ(j["spring_sets"].size(), 7u);
  EXPECT_EQ(j["spring_sets"][4]["name"], "D");
  EXPECT_NEAR(j["spring_sets"][4]["natural_frequency_hz"].get<double>(), 900.316, 1e-3);
  EXPECT_TRUE(j["spring_sets"][0]["band_continuous_hz"].is_array());
  const auto table = CsvTable::read(out / "force_vs_frequency.csv");
  EXPECT_EQ(table.row_count(), 146u);  // 50, 60, ..., 1500 Hz
  EXPECT_TRUE(table.has_column("force_n_F"));
  EXPECT_EQ(table.texts("best_set").back(), "F");
  EXPECT_NE(stdout_text().find("covered within the intermittent limit [Hz]: 50-1364"),
            std::string::npos)
      << stdout_text();
}

TEST_F(ActuatorCli, ReachComparesWithTheCameraValidation) {
  const fs::path out = dir_ / "reach";
  ASSERT_EQ(run("reach --no-plots --out " + out.string()), 0) << stderr_text();
  const auto table = CsvTable::read(out / "reach_vs_measured.csv");
  ASSERT_EQ(table.row_count(), 19u);
  EXPECT_EQ(table.numbers("f_real_hz")[0], 204.0);
  EXPECT_TRUE(CsvTable::read(out / "reach.csv").has_column("best_intermittent_um"));
  EXPECT_EQ(json_of(out / "reach.json")["measurements"], 19);
}

TEST_F(ActuatorCli, SampledTraceFitsBackToItsSine) {
  const fs::path sampled = dir_ / "sample", fitted = dir_ / "fit";
  ASSERT_EQ(run("sample --frequency-hz 1000 --rate-sa-s 8000 --amplitude-um 25 --noise-um 0.5 "
                "--duration-s 0.05 --no-plots --out " +
                sampled.string()),
            0)
      << stderr_text();
  const auto s = json_of(sampled / "sampling.json");
  EXPECT_EQ(s["samples_per_period"], 8.0);
  EXPECT_NEAR(s["zero_order_hold_worst_um"].get<double>(), 19.134, 1e-3);
  EXPECT_NEAR(s["linear_interpolation_worst_um"].get<double>(), 1.903, 1e-3);
  ASSERT_EQ(run("fit " + (sampled / "trace.csv").string() + " --no-plots --out " + fitted.string()),
            0)
      << stderr_text();
  const auto f = json_of(fitted / "fit.json");
  EXPECT_NEAR(f["frequency_hz"].get<double>(), 1000.0, 1.0);
  EXPECT_NEAR(f["amplitude_um"].get<double>(), 25.0, 0.5);
  EXPECT_NEAR(f["surface_speed_mm_s"].get<double>(), 2.0 * 3.14159265 * 1000.0 * 0.025, 3.0);
  EXPECT_EQ(CsvTable::read(fitted / "fit.csv").row_count(), 400u);
}

TEST_F(ActuatorCli, BatchWritesTheValidationTable) {
  for (const std::string f : {"400", "800"})
    ASSERT_EQ(run("sample --frequency-hz " + f +
                  " --amplitude-um 30 --duration-s 0.05 --noise-um 0.5 "
                  "--no-plots --out " +
                  (dir_ / ("s" + f)).string()),
              0);
  fs::create_directories(dir_ / "traces");
  fs::copy_file(dir_ / "s400/trace.csv", dir_ / "traces/a.csv");
  fs::copy_file(dir_ / "s800/trace.csv", dir_ / "traces/b.csv");
  write("traces/targets.csv", "trace,f_target_hz,a_target_um\na.csv,400,50\nb.csv,800,50\n");
  const fs::path out = dir_ / "table";
  ASSERT_EQ(run("fit --batch " + (dir_ / "traces").string() + " --no-plots --out " + out.string()),
            0)
      << stderr_text();
  const auto table = CsvTable::read(out / "validation_table.csv");
  ASSERT_EQ(table.row_count(), 2u);
  EXPECT_NEAR(table.numbers("err_a_pct")[1], 40.0, 1.0);
  EXPECT_NEAR(table.numbers("f_fit_hz")[1], 800.0, 0.8);
  EXPECT_EQ(json_of(out / "fits.json").size(), 2u);
}

TEST_F(ActuatorCli, MistakesFailWithoutWritingAFolder) {
  const fs::path sets =
      write("sets.toml",
            "[oscillator]\nmoving_mass_g = 200.0\nmass_kg = 1.0\n"
            "[motor]\ncontinuous_force_n = 30.3\nintermittent_force_n = 95.7\nstroke_mm = 12.7\n"
            "[[spring_sets]]\nname = \"none\"\n");
  EXPECT_NE(run("force " + sets.string() + " --out " + (dir_ / "out").string()), 0);
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  EXPECT_NE(stderr_text().find("sets.toml:3: key 'oscillator.mass_kg': unknown key"),
            std::string::npos)
      << stderr_text();
  EXPECT_NE(run("sample --frequency-hz 5000 --out " + (dir_ / "out").string()), 0);
  EXPECT_NE(stderr_text().find("Nyquist"), std::string::npos) << stderr_text();
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  EXPECT_NE(run("fit"), 0);
  EXPECT_NE(stderr_text().find("either a trace file or --batch"), std::string::npos);
}

}  // namespace
}  // namespace spreadsim::actuator
