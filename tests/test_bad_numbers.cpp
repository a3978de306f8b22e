// One rule for every number a scenario gives: finite, in range, and what it implies (steps,
// frames, memory, analysis grids) feasible, checked before any work starts, with an error naming
// the key. Each case below once ended in a silent success, a crash or an error naming no key.
#include <gtest/gtest.h>

#include <fstream>

#include "cli_fixture.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "process/spreading_setup.hpp"
#include "small_spread.hpp"
#include "tiny_study.hpp"

namespace spreadsim::process {
namespace {

struct BadNumber {
  std::vector<std::string> assignments;
  std::string named;  // what the error must say
};

std::string error_of(const std::vector<std::string>& assignments) {
  try {
    resolve_spreading_scenario(test::small_spread(assignments));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(BadNumbers, AreRefusedBeforeTheRunNamingTheKey) {
  const std::vector<BadNumber> cases{
      {{"spreading.traverse_velocity_mm_s=inf"}, "spreading.traverse_velocity_mm_s"},
      {{"spreading.tool_stop_x_mm=nan"}, "spreading.tool_stop_x_mm"},
      {{"kinematics.frequency_hz=inf"}, "kinematics.frequency_hz"},
      {{"material.friction=nan"}, "material.friction"},
      {{"geometry.bed_length_mm=inf"}, "geometry.bed_length_mm"},
      {{"tool.diameter_mm=inf"}, "tool.diameter_mm"},
      {{"simulation.gravity_m_s2=[0.0, 0.0, nan]"}, "simulation.gravity_m_s2"},
      {{"output.frames_every_s=inf"}, "output.frames_every_s"},
      {{"output.frames_every_s=1e-9", "spreading.relax_s=1.0"},
       "output.frames_every_s"},  // 600,000 frames
      {{"simulation.time_step_s=1e-30"}, "simulation.time_step_s"},
      {{"spreading.relax_s=1e300"}, "simulation.time_step_s"},
      {{"tool.segments=4294967299"}, "tool.segments"},
      {{"tool.segments=1e8"}, "tool.segments"},
      {{"powder.particles=99999999"}, "GiB"},
      {{"powder.seed=-1"}, "powder.seed"},
      {{"analysis.voxel_um=1e-3"}, "analysis.voxel_um"},
      {{"analysis.pixel_um=1e-3"}, "analysis.pixel_um"},
      {{"analysis.voxel_um=200"}, "analysis.bin_um"},
  };
  for (const auto& c : cases) {
    const std::string message = error_of(c.assignments);
    EXPECT_NE(message.find(c.named), std::string::npos)
        << c.assignments.front() << " gave: " << message;
  }
  EXPECT_EQ(error_of({"powder.seed=8"}), "");  // the rules refuse only what is wrong
}

TEST(BadNumbers, AToolThatCannotReachThePowderNamesTheKeysBehindIt) {
  const std::string above = error_of({"geometry.piston_end_height_um=-3000"});
  EXPECT_NE(above.find("geometry.gap_um"), std::string::npos) << above;
  EXPECT_NE(above.find("geometry.piston_end_height_um = -3000"), std::string::npos) << above;
  const std::string behind = error_of({"spreading.tool_stop_x_mm=-50"});
  EXPECT_NE(
      behind.find("spreading.tool_stop_x_mm = -50 mm must lie ahead of spreading.tool_start_x_mm"),
      std::string::npos)
      << behind;
  EXPECT_NE(behind.find("(its default)"), std::string::npos) << behind;
}

TEST(BadNumbers, IntegersAreParsedWithTheirRange) {
  ConfigDocument document =
      ConfigDocument::from_string("n = 4294967299\nf = 2.5\nok = 12\n", "test.toml");
  const ConfigSection root = document.root();
  EXPECT_THROW(root.integer("n", 0, 0, 1000), ConfigError);
  EXPECT_THROW(root.integer("f", 0, 0, 1000), ConfigError);
  EXPECT_EQ(root.integer("ok", 0, 0, 1000), 12);
  EXPECT_EQ(root.integer("absent", 7, 0, 1000), 7);
}

class BadNumbersCli : public test::CliTest {};

TEST_F(BadNumbersCli, AnExplicitRunThatBlowsUpFailsAndWritesNothing) {
  // Two particles at one place: the contact's normal is undefined and the state turns NaN.
  std::ofstream(dir_ / "particles.csv") << "id,x,y,z,diameter\n1,0.5e-3,0.5e-3,0.5e-3,30e-6\n"
                                           "2,0.5e-3,0.5e-3,0.5e-3,30e-6\n";
  write("coincident.toml",
        "[domain]\nmin_m = [0.0, 0.0, 0.0]\nmax_m = [1e-3, 1e-3, 1e-3]\n"
        "[simulation]\nduration_s = 1e-4\n[particles]\nfile = \"particles.csv\"\n");
  EXPECT_EQ(run("run " + (dir_ / "coincident.toml").string() + " --quiet --out " +
                (dir_ / "out").string()),
            3);  // a run that failed
  EXPECT_NE(stderr_text().find("not finite"), std::string::npos) << stderr_text();
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out"));
  for (const auto& entry : std::filesystem::directory_iterator(dir_))
    EXPECT_EQ(entry.path().filename().string().find(".out.incomplete"), std::string::npos)
        << entry.path();

  write("long.toml",
        "[domain]\nmin_m = [0.0, 0.0, 0.0]\nmax_m = [1e-3, 1e-3, 1e-3]\n"
        "[simulation]\nduration_s = 1e300\n[particles]\nfile = \"particles.csv\"\n");
  EXPECT_EQ(
      run("run " + (dir_ / "long.toml").string() + " --quiet --out " + (dir_ / "out").string()), 1);
  EXPECT_NE(stderr_text().find("simulation.time_step_s"), std::string::npos) << stderr_text();
}

TEST_F(BadNumbersCli, ExitStatusesFollowTheReadmesTable) {
  const std::string mini = test::mini_spread_file.string();
  EXPECT_EQ(run("--version"), 0);
  EXPECT_EQ(run("run --no-such-flag"), 2);
  EXPECT_EQ(run("kinematics equivalent --rpm nan --amplitude-mm 0.1"), 2);
  EXPECT_NE(stderr_text().find("finite"), std::string::npos) << stderr_text();
  EXPECT_EQ(run("xray simulate " + mini + " --window-mm 0,inf,0,1 --out " + (dir_ / "x").string()),
            2);
  // Finite, but 1e25 pixels: refused before anything is allocated (it used to segfault).
  EXPECT_EQ(run("xray simulate " + mini + " --window-mm 0,1e17,0,1 --energy-kev 30 --out " +
                (dir_ / "x").string()),
            1);
  EXPECT_NE(stderr_text().find("--pixel-um = 10 um makes"), std::string::npos) << stderr_text();
  EXPECT_EQ(run("analyze " + mini + " --window-mm 0,1e17,0,1 --out " + (dir_ / "x").string()), 1);
  EXPECT_NE(stderr_text().find("cells over the"), std::string::npos) << stderr_text();
  EXPECT_EQ(
      run("run " + mini + " --set powder.particles=0 --quiet --out " + (dir_ / "none").string()),
      1);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "none.partial"))
      << "a run that could not start left its folder";
  // The falling powder passes 0.05 m/s within the settle: the guard stops the run.
  EXPECT_EQ(run("run " + mini +
                " --set simulation.max_particle_speed_m_s=0.05 --quiet --threads 1 --out " +
                (dir_ / "unstable").string()),
            3);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "unstable.partial" / "scenario.toml"));
}

TEST_F(BadNumbersCli, AKilledRunsHiddenFolderIsRemovedByTheNextRun) {
  std::filesystem::create_directories(dir_ / ".out.incomplete-999999999" /
                                      "frames");  // no such process
  test::write_tiny_base(dir_, "1e-4");
  ASSERT_EQ(run("run " + (dir_ / "tiny" / "base.toml").string() + " --quiet --out " +
                (dir_ / "out").string()),
            0)
      << stderr_text();
  EXPECT_FALSE(std::filesystem::exists(dir_ / ".out.incomplete-999999999"));
}

}  // namespace
}  // namespace spreadsim::process
