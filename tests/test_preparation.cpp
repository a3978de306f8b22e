// Prepared powder (process/preparation.hpp): what a preparation depends on, and that a spreading
// run started from one is the run from scratch, bit for bit, whatever kinematic prepared it.
#include <gtest/gtest.h>

#include <fstream>

#include "cli_fixture.hpp"
#include "core/error.hpp"
#include "process/preparation.hpp"
#include "process/run_spreading.hpp"
#include "process/spreading_setup.hpp"
#include "small_spread.hpp"
#include "spreadsim/build_info.hpp"

namespace spreadsim::process {
namespace {

using test::small_spread;
using test::text_of;
const std::filesystem::path& mini = test::mini_spread_file;

SpreadingRunOptions options_for(const std::filesystem::path& out) {
  SpreadingRunOptions options;
  options.out_dir = out;
  return options;
}

TEST(PreparationTable, HoldsWhatActsBeforeTheSpreadStageAndNothingElse) {
  const toml::table table = preparation_table(resolve_spreading_scenario(small_spread()));
  for (const char* section :
       {"powder", "material", "geometry", "substrate", "tool", "simulation", "spreading"})
    EXPECT_TRUE(table.contains(section)) << section;
  for (const char* section : {"kinematics", "analysis", "output"})
    EXPECT_FALSE(table.contains(section)) << section;
  EXPECT_TRUE(table["spreading"]["settle_s"]);
  EXPECT_TRUE(table["spreading"]["tool_start_x_mm"]);
  EXPECT_FALSE(table["spreading"]["traverse_velocity_mm_s"]);

  const std::string id = preparation_id(small_spread());
  const std::vector<std::vector<std::string>> same{
      {"kinematics.type=none"},
      {"kinematics.type=counter_rotation", "kinematics.rpm=250"},
      {"kinematics.frequency_hz=239"},
      {"kinematics.amplitude_mm=0.02"},
      {"spreading.traverse_velocity_mm_s=50"},
      {"spreading.relax_s=0.01"},
      {"analysis.voxel_um=1.25"},
      {"output.frames_every_s=0.002"}};
  for (const auto& overrides : same)
    EXPECT_EQ(preparation_id(small_spread(overrides)), id) << overrides.front();
  for (const std::string other :
       {"powder.seed=8", "material.friction=0.5", "geometry.gap_um=80", "tool.diameter_mm=8",
        "substrate.surface_energy_factor=0.1", "spreading.lift_s=0.02"})
    EXPECT_NE(preparation_id(small_spread({other})), id) << other;
}

class Preparation : public test::ScratchFolderTest {};

TEST_F(Preparation, RunFromItIsTheRunFromScratchBitForBitAndAKilledOneContinues) {
  const SpreadingScenario oscillating = small_spread();
  ASSERT_TRUE(run_spreading(oscillating, options_for(dir_ / "scratch")).finished);

  // Prepared without a kinematic, in two sessions (a pause stands for a kill).
  SpreadingRunOptions prepare = options_for(dir_ / "prepared");
  prepare.preparation_only = true;
  prepare.pause_at_s = 0.02;
  const SpreadingScenario still =
      small_spread({"kinematics.type=none", "spreading.traverse_velocity_mm_s=40"});
  ASSERT_FALSE(run_spreading(still, prepare).finished);
  prepare.pause_at_s.reset();
  prepare.restart = true;
  const SpreadingOutcome prepared =
      run_spreading(scenario_of_work_folder(dir_ / "prepared.partial"), prepare);
  ASSERT_TRUE(prepared.finished);
  EXPECT_TRUE(prepared.preparation);
  EXPECT_TRUE(std::filesystem::is_regular_file(dir_ / "prepared" / "checkpoint.bin"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "prepared.partial"));
  // It stopped at the last step before the spread stage.
  const SpreadingScenario resolved = resolve_spreading_scenario(still);
  const double lift_end = *resolved.stages.settle_s + *resolved.stages.lift_s;
  const double dt = *resolved.numerics.time_step_s;
  EXPECT_LT(prepared.metrics["time_s"].get<double>(), lift_end);
  EXPECT_GE(prepared.metrics["time_s"].get<double>() + 1.0000001 * dt, lift_end);

  SpreadingRunOptions from = options_for(dir_ / "from_preparation");
  from.from_preparation = dir_ / "prepared";
  const SpreadingOutcome spread = run_spreading(oscillating, from);
  ASSERT_TRUE(spread.finished);
  EXPECT_EQ(text_of(dir_ / "scratch" / "final.csv"),
            text_of(dir_ / "from_preparation" / "final.csv"));
  EXPECT_EQ(spread.metrics["preparation"], (dir_ / "prepared").string());
  EXPECT_EQ(spread.metrics["spreadsim_commit"], build_info::commit());
  EXPECT_NE(std::string(build_info::commit()), "");
  EXPECT_NE(text_of(dir_ / "from_preparation" / "log.txt").find("from the preparation"),
            std::string::npos);
  // Its frames begin where it began.
  EXPECT_NE(
      text_of(dir_ / "from_preparation" / "particles.pvd").find("frames/particles_000000.vtp"),
      std::string::npos);
}

TEST_F(Preparation, RefusesAScenarioPreparedOtherwiseNamingTheKey) {
  SpreadingRunOptions prepare = options_for(dir_ / "prepared");
  prepare.preparation_only = true;
  prepare.pause_at_s = 1e-3;
  ASSERT_FALSE(run_spreading(small_spread(), prepare).finished);
  SpreadingRunOptions from = options_for(dir_ / "spread");
  from.from_preparation = dir_ / "prepared.partial";
  try {
    run_spreading(small_spread(), from);
    FAIL() << "an unfinished preparation was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unfinished preparation"), std::string::npos) << e.what();
  }
  prepare.pause_at_s.reset();
  prepare.restart = true;
  ASSERT_TRUE(run_spreading(small_spread(), prepare).finished);
  from.from_preparation = dir_ / "prepared";
  try {
    run_spreading(small_spread({"material.friction=0.5"}), from);
    FAIL() << "a preparation of another friction was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("material.friction = 0.5 here, 0.8 there"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir_ / "spread.partial"));
  from.from_preparation = dir_ / "nothing";
  EXPECT_THROW(run_spreading(small_spread(), from), Error);
}

class PrepareCli : public test::CliTest {};

TEST_F(PrepareCli, PrepareThenRunFromThePreparation) {
  const std::string small =
      "--set powder.particles=300 --set geometry.reservoir_length_mm=0.7 "
      "--set geometry.bed_length_mm=0.5 --set analysis.window_start_mm=0.1 "
      "--set analysis.window_length_mm=0.3 --quiet ";
  const std::string prepared = (dir_ / "prepared").string();
  ASSERT_EQ(run("prepare " + mini.string() + " " + small + "--out " + prepared), 0)
      << stderr_text();
  EXPECT_NE(stdout_text().find("prepared: " + prepared), std::string::npos) << stdout_text();
  ASSERT_EQ(run("run " + mini.string() + " " + small + "--set kinematics.type=none --out " +
                (dir_ / "spread").string() + " --from-preparation " + prepared),
            0)
      << stderr_text();
  EXPECT_NE(stdout_text().find("packing_fraction_mean"), std::string::npos);
  EXPECT_NE(run("run " + mini.string() + " --quiet --from-preparation " + prepared), 0);
  EXPECT_NE(stderr_text().find("powder.particles = 1000 here, 300 there"), std::string::npos)
      << stderr_text();
  EXPECT_NE(run("run --restart " + prepared + ".partial --from-preparation " + prepared), 0);
}

}  // namespace
}  // namespace spreadsim::process
