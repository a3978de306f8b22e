// A whole spreading run, end to end: every stage, the layer it lays (a regression of its metrics
// against tests/data/spreading_mini_expected.json), and a restart from a checkpoint that
// continues the run bit-identically.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "core/config.hpp"
#include "core/csv_table.hpp"
#include "core/error.hpp"
#include "process/roller_load.hpp"
#include "process/run_spreading.hpp"
#include "process/spreading_setup.hpp"
#include "small_spread.hpp"
#include "spreadsim/build_info.hpp"

namespace spreadsim::process {
namespace {

const std::filesystem::path data = std::filesystem::path(build_info::source_dir) / "tests" / "data";

SpreadingRunOptions options(const std::filesystem::path& out, bool restart = false,
                            std::optional<double> pause_at_s = std::nullopt) {
  SpreadingRunOptions o;
  o.out_dir = out;
  o.restart = restart;
  o.pause_at_s = pause_at_s;
  return o;
}

SpreadingScenario read_mini() {
  ConfigDocument document = ConfigDocument::from_file(data / "spreading_mini.toml");
  return read_spreading_scenario(document);
}

std::string text_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class SpreadingRun : public test::ScratchFolderTest {};

// thermo.csv of a whole run: the tool, behind the reservoir until the spread stage, carries no
// load before it; spreading, the powder it pushes resists its motion in +x; the piston rises by
// the lift and then rests; the particle count only falls (removal).
void expect_tool_loads_follow_the_stages(const std::filesystem::path& thermo) {
  const CsvTable table = CsvTable::read(thermo);
  const auto stage = table.texts("stage");
  const auto tool_fx = table.numbers("tool_fx_n"), tool_x = table.numbers("tool_x_m");
  const auto piston_z = table.numbers("piston_z_m"), particles = table.numbers("particles");
  ASSERT_GT(table.row_count(), 400u);
  double push_sum = 0.0;
  std::size_t spreading = 0;
  for (std::size_t r = 0; r < table.row_count(); ++r) {
    if (stage[r] == "settle" || stage[r] == "lift") {
      EXPECT_EQ(tool_fx[r], 0.0) << table.where(r);
    }
    if (stage[r] == "settle") {
      EXPECT_EQ(piston_z[r], piston_z[0]) << table.where(r);
    }
    if (stage[r] == "spread") {
      push_sum += tool_fx[r];
      ++spreading;
      EXPECT_GT(piston_z[r], piston_z[0]) << table.where(r);
      EXPECT_EQ(piston_z[r], piston_z.back()) << table.where(r);
    }
    if (r > 0) {
      EXPECT_LE(particles[r], particles[r - 1]) << table.where(r);
      EXPECT_GE(tool_x[r], tool_x[r - 1]) << table.where(r);
    }
  }
  ASSERT_GT(spreading, 100u);
  EXPECT_LT(push_sum / static_cast<double>(spreading), 0.0);
  EXPECT_LT(particles.back(), particles.front());  // the mini spread removes what falls off the bed
}

TEST_F(SpreadingRun, MiniSpreadLaysItsLayerAndARestartContinuesBitIdentically) {
  const SpreadingScenario scenario = read_mini();
  const SpreadingOutcome whole = run_spreading(scenario, options(dir_ / "whole"));
  ASSERT_TRUE(whole.finished);

  const SpreadingOutcome first_half =
      run_spreading(scenario, options(dir_ / "halves", false, 0.05));
  ASSERT_FALSE(first_half.finished);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "halves.partial" / "checkpoint.bin"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "halves"));
  const SpreadingOutcome second_half = run_spreading(
      scenario_of_work_folder(dir_ / "halves.partial"), options(dir_ / "halves", true));
  ASSERT_TRUE(second_half.finished);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "halves.partial"));
  EXPECT_EQ(text_of(dir_ / "whole" / "final.csv"), text_of(dir_ / "halves" / "final.csv"));
  EXPECT_EQ(whole.metrics["packing_fraction_mean"], second_half.metrics["packing_fraction_mean"]);
  EXPECT_EQ(whole.metrics["frames"], second_half.metrics["frames"]);
  EXPECT_EQ(text_of(dir_ / "whole" / "thermo.csv"), text_of(dir_ / "halves" / "thermo.csv"));
  expect_tool_loads_follow_the_stages(dir_ / "whole" / "thermo.csv");

  // The run folder holds what DESIGN.md section 8 lists.
  for (const char* file :
       {"scenario.toml", "metrics.json", "layer.json", "final.csv", "particles.pvd", "tool.pvd",
        "log.txt", "thermo.csv", "layer_top.png", "packing_field.png"})
    EXPECT_TRUE(std::filesystem::exists(dir_ / "whole" / file)) << file;
  EXPECT_NE(text_of(dir_ / "whole" / "tool.pvd").find("frames/tool_000001.vtp"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "whole" / "checkpoint.bin"));

  // Regression: the layer's metrics within the tolerances stated beside them.
  const nlohmann::json expected =
      nlohmann::json::parse(std::ifstream(data / "spreading_mini_expected.json"));
  for (const auto& [key, bounds] : expected["metrics"].items()) {
    const double value = whole.metrics[key];
    EXPECT_GE(value, bounds["min"].get<double>()) << key;
    EXPECT_LE(value, bounds["max"].get<double>()) << key;
  }
}

TEST_F(SpreadingRun, RunawayGuardStopsWithTheStateAndKeepsTheWorkFolder) {
  SpreadingScenario scenario = read_mini();
  scenario.numerics.max_particle_speed_m_s =
      0.05;  // the falling powder passes this within the settle
  try {
    run_spreading(scenario, options(dir_ / "unstable"));
    FAIL() << "the guard did not stop the run";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("unstable"), std::string::npos) << message;
    EXPECT_NE(message.find("simulation.max_particle_speed_m_s"), std::string::npos) << message;
  }
  EXPECT_TRUE(std::filesystem::exists(dir_ / "unstable.partial" / "scenario.toml"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "unstable"));
}

// A roller that the powder's load swings beyond the width stops the run, its work folder kept.
TEST_F(SpreadingRun, ADrivenRollerSwingingBeyondTheWidthStopsTheRun) {
  const SpreadingScenario scenario = test::small_spread(
      {"kinematics.actuator.spring_sets_file='" + (data / "actuator_light.toml").string() + "'"});
  try {
    run_spreading(scenario, options(dir_ / "astray"));
    FAIL() << "a roller swinging beyond the width went on";
  } catch (const RunFailed& e) {
    EXPECT_NE(std::string(e.what()).find("the actuator-driven roller swung"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(std::filesystem::exists(dir_ / "astray.partial" / "actuator.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "astray"));
}

class SpreadingCli : public test::CliTest {};

TEST_F(SpreadingCli, SigtermWritesACheckpointAndTheRunContinuesFromIt) {
  const std::string small =
      (data / "spreading_mini.toml").string() +
      " --set powder.particles=300 --set geometry.reservoir_length_mm=0.7 --quiet --threads 1";
  const std::string out = (dir_ / "stopped").string();
  // Started in the background, stopped once its lift has begun.
  const std::string script =
      std::string(SPREADSIM_BINARY) + " run " + small + " --out " + out + " 2>" +
      (dir_ / "stopped.err").string() + " & pid=$!; n=0; until grep -qs 'lift begins' " + out +
      ".partial/log.txt || [ $n -ge 1200 ]; do sleep 0.05; n=$((n + 1)); done; "
      "kill -TERM $pid; wait $pid; echo $? > " +
      (dir_ / "rc").string();
  ASSERT_EQ(std::system(script.c_str()), 0);
  EXPECT_EQ(text_of(dir_ / "rc"), "143\n");  // 128 + SIGTERM
  EXPECT_NE(text_of(dir_ / "stopped.err").find("--restart " + out + ".partial"), std::string::npos)
      << text_of(dir_ / "stopped.err");
  ASSERT_TRUE(std::filesystem::exists(dir_ / "stopped.partial" / "checkpoint.bin"));
  EXPECT_NE(text_of(dir_ / "stopped.partial" / "log.txt").find("stopped by signal 15"),
            std::string::npos);
  ASSERT_EQ(run("run --restart " + out + ".partial --quiet"), 0) << stderr_text();
  EXPECT_TRUE(std::filesystem::exists(dir_ / "stopped" / "metrics.json"));
}

TEST_F(SpreadingCli, CheckResolvesTheScenarioAndRunsNothing) {
  const std::string mini = (data / "spreading_mini.toml").string();
  const std::string out = (dir_ / "checked").string();
  ASSERT_EQ(run("run " + mini + " --check --out " + out), 0) << stderr_text();
  EXPECT_NE(stdout_text().find("mini: spreading run of 1000 particles"), std::string::npos)
      << stdout_text();
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(out + ".partial"));
  // The error the run would stop at, before anything is written.
  EXPECT_EQ(run("run " + mini + " --check --set geometry.piston_end_height_um=-3000 --out " + out),
            1);
  EXPECT_NE(stderr_text().find("geometry.gap_um"), std::string::npos) << stderr_text();
  // --unset removes a key so that its default applies; a key the scenario lacks is an error.
  EXPECT_EQ(run("run " + mini + " --check --set kinematics.rpm=250"), 1);
  EXPECT_NE(stderr_text().find("not both"), std::string::npos) << stderr_text();
  EXPECT_EQ(
      run("run " + mini + " --check --unset kinematics.frequency_hz --set kinematics.rpm=250"), 0)
      << stderr_text();
  EXPECT_EQ(run("run " + mini + " --check --unset kinematics.frequncy_hz"), 1);
  EXPECT_NE(stderr_text().find("nothing to unset"), std::string::npos) << stderr_text();
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(SpreadingCli, PauseAndRestartFromTheCommandLine) {
  const std::string mini = (data / "spreading_mini.toml").string();
  const std::string out = (dir_ / "cli").string();
  ASSERT_EQ(run("run " + mini + " --quiet --out " + out + " --pause-at-s 0.004"), 0)
      << stderr_text();
  EXPECT_NE(stdout_text().find("paused"), std::string::npos);
  // A restart continues the run as it was started: no scenario, no overrides.
  EXPECT_NE(run("run --restart " + out + ".partial --set powder.seed=2"), 0);
  EXPECT_NE(stderr_text().find("--restart"), std::string::npos) << stderr_text();
  EXPECT_EQ(run("run --restart " + out + ".partial --out " + (dir_ / "elsewhere").string()), 1);
  EXPECT_NE(stderr_text().find("names another"), std::string::npos) << stderr_text();
  ASSERT_EQ(run("run --restart " + out + ".partial --quiet --pause-at-s 0.008"), 0)
      << stderr_text();
  EXPECT_NE(stdout_text().find("paused"), std::string::npos);
  EXPECT_NE(text_of(dir_ / "cli.partial" / "log.txt").find("restart from the checkpoint at t = "),
            std::string::npos);
  EXPECT_NE(run("run --restart " + (dir_ / "nothing").string()), 0);
  EXPECT_NE(stderr_text().find("no unfinished run"), std::string::npos) << stderr_text();
  // A copy of the work folder without its suffix is named back, not taken for a finished run's.
  std::filesystem::copy(dir_ / "cli.partial", dir_ / "copied",
                        std::filesystem::copy_options::recursive);
  EXPECT_EQ(run("run --restart " + (dir_ / "copied").string()), 1);
  EXPECT_NE(stderr_text().find("rename it to " + (dir_ / "copied.partial").string()),
            std::string::npos)
      << stderr_text();
  EXPECT_FALSE(std::filesystem::exists(dir_ / "copied.partial"));
}

// A run with the tool vibrating vertically a quarter period ahead and the plate vibrating too,
// from x = 0.15 mm: thermo.csv's tool and bed positions follow their sines from there through the
// spread stage, hold still before, and the plate is back at rest when the layer is analysed.
TEST_F(SpreadingRun, AVibratingToolAndPlateMoveInTheRunAsTheirSines) {
  const SpreadingScenario scenario = test::small_spread(
      {"kinematics.start_x_mm=0.15",
       "kinematics.terms=[{type='vertical_oscillation', amplitude_um=5, frequency_hz=477, "
       "phase_deg=90}, {type='vertical_oscillation', body='plate', amplitude_um=2, "
       "frequency_hz=800}]"});
  const SpreadingSetup setup = build_spreading_setup(scenario);
  ASSERT_TRUE(run_spreading(scenario, options(dir_ / "run")).finished);
  const CsvTable table = CsvTable::read(dir_ / "run" / "thermo.csv");
  const auto time = table.numbers("time_s"), tool_y = table.numbers("tool_y_m"),
             tool_z = table.numbers("tool_z_m"), bed_z = table.numbers("bed_z_m");
  const auto stage = table.texts("stage");
  const double start = setup.stages.kinematics_start_s, z0 = setup.bodies[2].motion.origin.z;
  const double w_tool = 2 * std::numbers::pi * 477.0, w_plate = 2 * std::numbers::pi * 800.0;
  std::size_t spreading = 0;
  for (std::size_t r = 0; r < table.row_count(); ++r) {
    const double tau = time[r] - start;
    if (stage[r] == "spread" && tau > 0.0 && time[r] < setup.stages.spread_end_s - 1.0 / 800.0) {
      ++spreading;
      EXPECT_NEAR(tool_z[r] - z0, 5e-6 * std::cos(w_tool * tau), 1e-10) << table.where(r);
      EXPECT_NEAR(tool_y[r], 87e-6 * std::sin(w_tool * tau), 1e-10) << table.where(r);
      EXPECT_NEAR(bed_z[r], 2e-6 * std::sin(w_plate * tau), 1e-11) << table.where(r);
    }
    if (stage[r] == "settle" || stage[r] == "lift" || tau < 0.0) {
      EXPECT_EQ(bed_z[r], 0.0) << table.where(r);
      EXPECT_EQ(tool_y[r], 0.0) << table.where(r);
      EXPECT_NEAR(tool_z[r], z0, 1e-11) << table.where(r);  // 9 digits in thermo.csv
    }
    if (stage[r] == "analyse") {
      EXPECT_NEAR(bed_z[r], 0.0, 1e-15) << table.where(r);
    }
  }
  EXPECT_GT(spreading, 15u);
}

// The roller's transverse oscillation driven by a heavily damped actuator (its transient gone
// before the analysis window): the roller swings at the amplitude the actuator model gives it
// without powder (the powder's load being a ten-thousandth of the drive's force), the trace holds
// a row per controller sample, and a restart continues the same run.
TEST_F(SpreadingRun, AnActuatorDrivenRollerSwingsAsTheModelSaysAndARestartContinuesIt) {
  const std::string design = (data / "actuator_damped.toml").string();
  const SpreadingScenario scenario = test::small_spread(
      {"kinematics.frequency_hz=1000", "kinematics.amplitude_mm=0.02",
       "analysis.window_length_mm=0.4", "kinematics.actuator.spring_sets_file='" + design + "'"});
  const SpreadingOutcome whole = run_spreading(scenario, options(dir_ / "whole"));
  ASSERT_TRUE(whole.finished);
  const nlohmann::json& m = whole.metrics;
  EXPECT_EQ(m["actuator_spring_set"], "stiff");
  EXPECT_NEAR(m["actuator_commanded_amplitude_um"].get<double>(), 20.0, 1e-9);
  const double free = m["actuator_free_amplitude_um"];
  EXPECT_NEAR(free, 20.0 * std::sin(std::numbers::pi / 8) / (std::numbers::pi / 8), 1e-9);
  EXPECT_NEAR(m["actuator_amplitude_um"].get<double>(), free, 0.01 * free);
  EXPECT_NEAR(m["actuator_frequency_hz"].get<double>(), 1000.0, 5.0);
  EXPECT_LT(m["actuator_powder_load_rms_n"].get<double>(),
            1e-3 * m["actuator_drive_force_amplitude_n"].get<double>());

  const CsvTable trace = CsvTable::read(dir_ / "whole" / "actuator.csv");
  const auto time = trace.numbers("time_s");
  const SpreadingSetup setup = build_spreading_setup(scenario);
  const double start = setup.stages.kinematics_start_s, end = setup.stages.relax_end_s;
  ASSERT_GT(time.size(), 20u);
  EXPECT_GE(time.front(), start);
  EXPECT_NEAR(static_cast<double>(time.size()), (end - start) * 8000.0 + 1.0, 2.0);

  const double middle = 0.5 * (start + end);
  ASSERT_FALSE(run_spreading(scenario, options(dir_ / "halves", false, middle)).finished);
  ASSERT_TRUE(run_spreading(scenario_of_work_folder(dir_ / "halves.partial"),
                            options(dir_ / "halves", true))
                  .finished);
  EXPECT_EQ(text_of(dir_ / "whole" / "actuator.csv"), text_of(dir_ / "halves" / "actuator.csv"));
  EXPECT_EQ(text_of(dir_ / "whole" / "final.csv"), text_of(dir_ / "halves" / "final.csv"));

  // `spreadsim actuator load`: the run's own load series, set and roller; the amplitude its
  // component at 1000 Hz moves the design's roller by, through |k - m w^2 + i b w|.
  const RollerLoad load = roller_load(dir_ / "whole", {});
  EXPECT_EQ(load.source, dir_ / "whole" / "actuator.csv");
  EXPECT_EQ(load.spring_set, "stiff");
  EXPECT_DOUBLE_EQ(load.load_scale, 80.0 / 0.36);
  EXPECT_NEAR(static_cast<double>(load.samples), (load.to_s - load.from_s) * 8000.0, 1.0);
  const double w = 2 * std::numbers::pi * 1000.0;
  EXPECT_NEAR(load.dynamic_stiffness_n_m, std::hypot(8e6 - 0.2 * w * w, 500.0 * w), 1e-3);
  EXPECT_GT(load.harmonic_n, 0.0);
  EXPECT_LE(load.harmonic_n, 2.0 * std::sqrt(2.0) * load.rms_n);
  EXPECT_DOUBLE_EQ(load.amplitude_change_m, load.harmonic_n / load.dynamic_stiffness_n_m);
}

// A prescribed run's thermo.csv serves only where its rows resolve the oscillation.
TEST_F(SpreadingRun, TheRollerLoadOfAPrescribedRunNeedsRowsThatResolveTheOscillation) {
  const SpreadingScenario scenario =
      test::small_spread({"kinematics.frequency_hz=1000", "kinematics.amplitude_mm=0.02",
                          "analysis.window_length_mm=0.4", "output.thermo_every_s=4e-4"});
  ASSERT_TRUE(run_spreading(scenario, options(dir_ / "coarse")).finished);
  try {
    roller_load(dir_ / "coarse", {});
    FAIL() << "a load sampled coarser than the oscillation was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("run it again with output.thermo_every_s = 0.00025"),
              std::string::npos)
        << e.what();
  }
  const SpreadingScenario fine =
      test::small_spread({"kinematics.frequency_hz=1000", "kinematics.amplitude_mm=0.02",
                          "analysis.window_length_mm=0.4", "output.thermo_every_s=2e-5"});
  ASSERT_TRUE(run_spreading(fine, options(dir_ / "fine")).finished);
  const RollerLoad load = roller_load(dir_ / "fine", {"", "B", 0.1});
  EXPECT_EQ(load.source, dir_ / "fine" / "thermo.csv");
  EXPECT_EQ(load.spring_set, "B");
  EXPECT_DOUBLE_EQ(load.load_scale, 0.1 / 0.36e-3);
  EXPECT_NEAR(static_cast<double>(load.samples), (load.to_s - load.from_s) / 2e-5,
              4.0);  // rows a whole number of steps apart
  EXPECT_GT(load.harmonic_n, 0.0);
}

// Three layers one on another (tests/data/spreading_layers.toml): each layer is judged when its
// relax ends, the stack over the window from the plate where it then lies; every layer adds
// solid, the stack's top stays under the tool's lowest point (bar a particle), and a run paused
// between layers continues to the same layers and the same final state.
TEST_F(SpreadingRun, ThreeLayersSpreadOneOnAnotherEachJudgedAndARestartKeepsThem) {
  ConfigDocument document = ConfigDocument::from_file(data / "spreading_layers.toml");
  const SpreadingScenario scenario = read_spreading_scenario(document);
  const SpreadingOutcome whole = run_spreading(scenario, options(dir_ / "whole"));
  ASSERT_TRUE(whole.finished);
  const SpreadingSetup setup = build_spreading_setup(scenario);
  const CsvTable layers = CsvTable::read(dir_ / "whole" / "layers.csv");
  ASSERT_EQ(layers.row_count(), 3u);
  ASSERT_EQ(whole.metrics["layers"].size(), 3u);
  const auto plate = layers.numbers("plate_z_um"), solid = layers.numbers("solid_um");
  const auto height = layers.numbers("mean_layer_height_um");
  const auto deposited = layers.numbers("deposited_solid_um");
  const double gap_um = 100.0, thickness_um = 50.0, largest_um = setup.largest_diameter_m * 1e6;
  for (std::size_t k = 0; k < 3; ++k) {
    SCOPED_TRACE("layer " + std::to_string(k + 1));
    EXPECT_NEAR(plate[k], -thickness_um * static_cast<double>(k), 1e-9);
    EXPECT_GT(deposited[k], 0.0);
    EXPECT_NEAR(solid[k], (k > 0 ? solid[k - 1] : 0.0) + deposited[k], 1e-9);
    // The tool's lowest point passes gap + k thicknesses above the plate.
    EXPECT_LT(height[k], gap_um + thickness_um * static_cast<double>(k) + largest_um);
    if (k > 0) {
      EXPECT_GT(height[k], height[k - 1]);
    }
  }
  // The last row is the run's own analysis of the stack, from the plate at its lowest.
  EXPECT_EQ(layers.numbers("packing_fraction_mean")[2], whole.metrics["packing_fraction_mean"]);
  EXPECT_NEAR(whole.metrics["substrate_z_mm"].get<double>(), -0.1, 1e-15);
  // Every particle is in the final state or was removed.
  EXPECT_EQ(whole.metrics["particles"].get<std::int64_t>() +
                whole.metrics["particles_removed"].get<std::int64_t>(),
            1500);

  // Paused during the second layer's return, after the first was judged.
  const double pause = setup.stages.later_layers[0].lift_start_s - 2e-3;
  ASSERT_FALSE(run_spreading(scenario, options(dir_ / "halves", false, pause)).finished);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "halves.partial" / "layer_1.json"));
  ASSERT_TRUE(run_spreading(scenario_of_work_folder(dir_ / "halves.partial"),
                            options(dir_ / "halves", true))
                  .finished);
  EXPECT_EQ(text_of(dir_ / "whole" / "layers.csv"), text_of(dir_ / "halves" / "layers.csv"));
  EXPECT_EQ(text_of(dir_ / "whole" / "final.csv"), text_of(dir_ / "halves" / "final.csv"));
}

}  // namespace
}  // namespace spreadsim::process
