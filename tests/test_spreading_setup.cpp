// The spreading scenario and its set-up: keys and their errors, the study's defaults, the fill
// grid, where the tool and the piston are at each stage, and the resolved scenario.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/error.hpp"
#include "dem/body_surface.hpp"
#include "geometry/mesh_index.hpp"
#include "motion/motion_law.hpp"
#include "process/posed_bodies.hpp"
#include "process/spreading_setup.hpp"
#include "spreadsim/build_info.hpp"

namespace spreadsim::process {
namespace {

std::filesystem::path mini_file() {
  return std::filesystem::path(build_info::source_dir) / "tests" / "data" / "spreading_mini.toml";
}

SpreadingScenario read_mini(const std::vector<std::string>& overrides = {}) {
  ConfigDocument document = ConfigDocument::from_file(mini_file());
  for (const auto& o : overrides) document.apply_override(o);
  return read_spreading_scenario(document);
}

std::string error_of(const std::vector<std::string>& overrides) {
  try {
    read_mini(overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// The error building the set-up from the mini scenario gives (empty: none).
std::string setup_error_of(const std::vector<std::string>& overrides) {
  try {
    build_spreading_setup(read_mini(overrides));
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(SpreadingScenario, DefaultsAreTheStudysSetUp) {
  ConfigDocument document = ConfigDocument::from_string("[spreading]\n", "defaults.toml");
  const SpreadingScenario sc = read_spreading_scenario(document);
  EXPECT_EQ(sc.powder.particles, 42000);
  EXPECT_DOUBLE_EQ(sc.powder.d50_m, 31.5e-6);
  EXPECT_DOUBLE_EQ(sc.powder.cutoff_m, 88e-6);
  EXPECT_DOUBLE_EQ(sc.bed.width_m, 1e-3);
  EXPECT_DOUBLE_EQ(sc.bed.bed_length_m, 12e-3);
  EXPECT_DOUBLE_EQ(sc.bed.gap_m, 100e-6);
  EXPECT_DOUBLE_EQ(sc.stages.traverse_velocity_m_s, 25e-3);
  EXPECT_DOUBLE_EQ(sc.analysis.window_start_m, 3e-3);
  EXPECT_DOUBLE_EQ(sc.analysis.window_length_m, 5e-3);
  EXPECT_DOUBLE_EQ(sc.analysis.bin_m, 100e-6);
  EXPECT_DOUBLE_EQ(sc.analysis.voxel_m, 2.5e-6);
  EXPECT_EQ(sc.tool.shape, ToolShape::roller);
  EXPECT_DOUBLE_EQ(sc.tool.diameter_m, 10e-3);
  EXPECT_EQ(sc.tool.segments, 125);
  EXPECT_EQ(sc.kinematics.type, Kinematic::none);
  EXPECT_DOUBLE_EQ(sc.material.surface_energy_j_m2, 0.64e-3);
  EXPECT_DOUBLE_EQ(sc.bed.substrate_surface_energy_factor, 1.0);
}

TEST(SpreadingScenario, OscillationFrequencyFollowsFromTheEquivalentRpm) {
  // data/reference/oscillation_equivalence.csv: 500 rpm is 477 Hz at 1 degree or 0.087 mm.
  const auto read = [](const std::string& kinematics) {
    ConfigDocument document =
        ConfigDocument::from_string("[spreading]\n[kinematics]\n" + kinematics, "k.toml");
    return read_spreading_scenario(document);
  };
  const auto transverse =
      read("type = \"transverse_oscillation\"\namplitude_mm = 0.087\nrpm = 500\n");
  EXPECT_NEAR(transverse.kinematics.frequency_hz, 477.0, 0.005 * 477.0);
  const auto angular = read("type = \"angular_oscillation\"\namplitude_deg = 1\nrpm = 500\n");
  EXPECT_NEAR(angular.kinematics.frequency_hz, 477.0, 0.005 * 477.0);
  EXPECT_NEAR(angular.kinematics.amplitude_rad, std::numbers::pi / 180.0, 1e-15);
  const auto rotation = read_mini({"kinematics.type=counter_rotation", "kinematics.rpm=250"});
  EXPECT_EQ(rotation.kinematics.type, Kinematic::counter_rotation);
  EXPECT_DOUBLE_EQ(rotation.kinematics.rpm, 250.0);
}

TEST(SpreadingScenario, ErrorsNameFileLineAndKey) {
  EXPECT_NE(error_of({"kinematics.type=spin"}).find("kinematics.type"), std::string::npos);
  EXPECT_NE(error_of({"kinematics.rpm=500"}).find("kinematics.rpm"),
            std::string::npos);  // and frequency_hz
  EXPECT_NE(error_of({"kinematics.type=counter_rotation"}).find("kinematics.rpm"),
            std::string::npos);
  EXPECT_NE(error_of({"analysis.window_length_mm=5"}).find("analysis.window_length_mm"),
            std::string::npos);
  EXPECT_NE(error_of({"powder.d90_um=20"}).find("powder.d90_um"), std::string::npos);
  EXPECT_NE(error_of({"tool.colour=\"red\""}).find("tool.colour"), std::string::npos);
  EXPECT_NE(error_of({"tool.type=blade", "kinematics.type=counter_rotation", "kinematics.rpm=10"})
                .find("kinematics.type"),
            std::string::npos);
  const std::string located = error_of({"geometry.gap_um=-1"});
  EXPECT_NE(located.find("geometry.gap_um"), std::string::npos);
  EXPECT_NE(located.find("must be positive"), std::string::npos);
}

// The resolved scenario as text, expecting that reading it gives the same text.
std::string resolved_text_reading_back_to_itself(const SpreadingSetup& setup) {
  std::ostringstream first;
  first << scenario_table(setup.resolved);
  ConfigDocument again = ConfigDocument::from_string(first.str(), "resolved.toml");
  std::ostringstream second;
  second << scenario_table(read_spreading_scenario(again));
  EXPECT_EQ(first.str(), second.str());
  return first.str();
}

TEST(SpreadingScenario, ResolvedScenarioReadsBackToItself) {
  const SpreadingSetup setup = build_spreading_setup(read_mini());
  const std::string first = resolved_text_reading_back_to_itself(setup);
  EXPECT_NE(first.find("time_step_s"), std::string::npos);
  EXPECT_NE(first.find("tool_start_x_mm"), std::string::npos);
}

// The powder's surface energies scattered from particle to particle: read, resolved and read
// back; a body's material has no such table, and a factor range must be a range.
TEST(SpreadingScenario, SurfaceEnergyScatterIsThePowdersAndReadsBack) {
  const std::string scatter =
      "material.surface_energy_scatter={distribution='normal', cv=0.3, seed=4}";
  const SpreadingSetup setup = build_spreading_setup(read_mini({scatter}));
  const dem::SurfaceEnergyScatter& s = setup.resolved.material.surface_energy_scatter;
  EXPECT_EQ(s.distribution, dem::ScatterDistribution::normal);
  EXPECT_EQ(s.cv, 0.3);
  EXPECT_EQ(s.seed, 4u);
  EXPECT_EQ(setup.simulation.material.surface_energy_scatter.cv, 0.3);
  EXPECT_NE(resolved_text_reading_back_to_itself(setup).find("[material.surface_energy_scatter]"),
            std::string::npos);
  EXPECT_NE(error_of({"materials.coating.surface_energy_scatter={distribution='normal'}"})
                .find("materials.coating.surface_energy_scatter.distribution': unknown key"),
            std::string::npos);
  EXPECT_NE(error_of({"material.surface_energy_scatter={distribution='normal', max_factor=0.005}"})
                .find("material.surface_energy_scatter.max_factor"),
            std::string::npos);
  EXPECT_NE(error_of({"material.surface_energy_scatter.cv=0.2"}).find("distribution"),
            std::string::npos);
}

TEST(SpreadingSetup, FillGridHoldsEveryParticleInTheReservoirWithoutOverlap) {
  const SpreadingSetup setup = build_spreading_setup(read_mini());
  const auto& p = setup.particles;
  ASSERT_EQ(p.size(), 1000u);
  const auto& bed = setup.resolved.bed;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GE(p.position[i].x - p.radius[i], -bed.reservoir_length_m - 1e-15);
    EXPECT_LE(p.position[i].x + p.radius[i], 1e-15);
    EXPECT_GE(p.position[i].y - p.radius[i], -1e-15);
    EXPECT_LE(p.position[i].y + p.radius[i], bed.width_m + 1e-15);
    EXPECT_GE(p.position[i].z - p.radius[i], -setup.reservoir_depth_m - 1e-15);
    EXPECT_LE(p.position[i].z + p.radius[i], 1e-15);
  }
  double closest_gap = 1.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      closest_gap =
          std::min(closest_gap, norm(p.position[i] - p.position[j]) - p.radius[i] - p.radius[j]);
  EXPECT_GE(closest_gap, 0.0);
  // The same seed gives the same powder; another seed another.
  const SpreadingSetup again = build_spreading_setup(read_mini());
  EXPECT_EQ(again.particles.position, p.position);
  EXPECT_EQ(again.particles.radius, p.radius);
  EXPECT_NE(build_spreading_setup(read_mini({"powder.seed=8"})).particles.radius, p.radius);
}

double lowest_z(const geometry::TriangleMesh& mesh) {
  double z = 1e300;
  for (const auto& v : mesh.vertices) z = std::min(z, v.z);
  return z;
}

double highest_z(const geometry::TriangleMesh& mesh) {
  double z = -1e300;
  for (const auto& v : mesh.vertices) z = std::max(z, v.z);
  return z;
}

// The roller coated with a low-friction, low-adhesion material: the tool's contacts have the
// pair's constants, the bed's and the piston's the powder's, and the resolved scenario reads back.
const std::vector<std::string> kCoatedRoller = {
    "materials.coating.friction=0.1", "materials.coating.surface_energy_j_m2=0.0064e-3",
    "material_pairs=[{materials=[\"powder\", \"coating\"], rolling_friction=0.01}]",
    "tool.material=\"coating\""};

TEST(SpreadingSetup, ACoatedRollerTouchesThePowderWithThePairsConstants) {
  const SpreadingSetup setup = build_spreading_setup(read_mini(kCoatedRoller));
  ASSERT_EQ(setup.bodies.size(), 3u);
  const dem::MeshWall& tool = setup.bodies[2];
  ASSERT_EQ(tool.name, "tool");
  ASSERT_TRUE(tool.contact);
  EXPECT_EQ(tool.contact->friction, 0.1);
  EXPECT_EQ(tool.contact->rolling_friction, 0.01);
  EXPECT_NEAR(tool.contact->surface_energy, 0.064e-3, 1e-15);  // sqrt(0.64e-3 * 0.0064e-3)
  EXPECT_EQ(tool.contact->normal_stiffness, 0.1);              // the powder's, not set for it
  EXPECT_FALSE(setup.bodies[0].contact);
  EXPECT_FALSE(setup.bodies[1].contact);
  const std::string first = resolved_text_reading_back_to_itself(setup);
  EXPECT_NE(first.find("[materials.coating]"), std::string::npos) << first;
}

TEST(SpreadingScenario, BodyMaterialMistakesNameTheirKeys) {
  const auto key_of = [](std::vector<std::string> overrides) {
    try {
      read_mini(overrides);
    } catch (const ConfigError& e) {
      return e.key();
    }
    return std::string("no error");
  };
  EXPECT_EQ(key_of({"tool.material=\"coating\""}), "tool.material");  // not defined
  EXPECT_EQ(
      key_of({"materials.coating.friction=0.1", "tool.material=\"coating\"", "tool.friction=0.2"}),
      "tool.friction");
  EXPECT_EQ(key_of({"materials.coating.normal_model=\"hertz\"",
                    "materials.coating.youngs_modulus_pa=1e9"}),
            "materials.coating.normal_model");
  EXPECT_EQ(key_of({"materials.powder.friction=0.1"}), "materials.powder");
  EXPECT_EQ(key_of({"materials.coating.friction=0.1",
                    "material_pairs=[{materials=[\"coating\", \"coating\"]}]"}),
            "material_pairs[0].materials");
  EXPECT_EQ(key_of({"materials.coating.friction=0.1",
                    "material_pairs=[{materials=[\"powder\", \"coating\"], restitution=2}]"}),
            "material_pairs[0].restitution");
  EXPECT_EQ(key_of({"materials.coating.friction=0.1", "substrate.material=\"coating\"",
                    "substrate.surface_energy_factor=0.5"}),
            "substrate.surface_energy_factor");
}

TEST(SpreadingSetup, ToolAndPistonMoveStageByStage) {
  const SpreadingSetup setup = build_spreading_setup(read_mini());
  const auto& st = setup.stages;
  EXPECT_LT(0.0, st.settle_end_s());
  EXPECT_LT(st.settle_end_s(), st.lift_end_s);
  EXPECT_LT(st.lift_end_s, st.spread_end_s);
  EXPECT_LT(st.spread_end_s, st.relax_end_s);
  EXPECT_EQ(stage_at(st, 0.5 * st.settle_end_s()), "settle");
  EXPECT_EQ(stage_at(st, st.lift_end_s), "spread");
  EXPECT_EQ(stage_at(st, st.relax_end_s), "analyse");

  ASSERT_EQ(setup.bodies.size(), 3u);
  const auto& bed = setup.resolved.bed;
  const PosedBodies posed(setup.bodies, bed.width_m);
  const auto& tool = setup.bodies[2].motion;
  // Behind the reservoir until the lift ends, its lowest point at the gap; then across the bed.
  EXPECT_LT(tool.at(st.lift_end_s).position.x, -bed.reservoir_length_m);
  EXPECT_NEAR(lowest_z(posed.at(0.0)[2]), bed.gap_m, 1e-12);
  EXPECT_EQ(tool.at(0.0).position.x, tool.at(st.lift_end_s).position.x);
  EXPECT_NEAR(tool.at(st.spread_end_s).position.x, *setup.resolved.stages.tool_stop_x_m, 1e-12);
  EXPECT_GT(*setup.resolved.stages.tool_stop_x_m, bed.bed_length_m);
  // Transverse oscillation only while spreading.
  EXPECT_EQ(tool.at(st.lift_end_s - 1e-6).position.y, 0.0);
  EXPECT_NE(tool.at(st.lift_end_s + 3e-4).velocity.y, 0.0);
  EXPECT_EQ(tool.at(st.relax_end_s).velocity.y, 0.0);
  // The piston lifts its top from the reservoir floor to the gap height, at rest at both ends.
  const auto piston_top = [&](double t) { return highest_z(posed.at(t)[1]); };
  EXPECT_NEAR(piston_top(st.settle_end_s()), -setup.reservoir_depth_m, 1e-12);
  EXPECT_NEAR(piston_top(st.lift_end_s), bed.gap_m, 1e-12);
  EXPECT_EQ(setup.bodies[1].motion.at(st.lift_end_s).velocity.z, 0.0);
}

// The study's transverse oscillation with a vertical vibration a quarter period ahead of it and
// a slow counter-rotation, all three from where the tool reaches x = 0.2 mm (past the piston,
// which the tool clears by nothing).
const std::vector<std::string> kCombinedMotion{
    "kinematics.start_x_mm=0.2",
    "kinematics.terms=[{type='vertical_oscillation', amplitude_um=5, frequency_hz=477, "
    "phase_deg=90}, {type='counter_rotation', rpm=60}]"};

TEST(SpreadingSetup, MotionTermsAddUpFromWhereTheToolReachesTheirStart) {
  const SpreadingSetup setup = build_spreading_setup(read_mini(kCombinedMotion));
  const auto& st = setup.stages;
  const auto& stages = setup.resolved.stages;
  const auto& tool = setup.bodies[2].motion;
  const double v = stages.traverse_velocity_m_s, x0 = *stages.tool_start_x_m;
  const double start = st.lift_end_s + (0.2e-3 - x0) / v;
  ASSERT_NEAR(st.kinematics_start_s, start, 1e-15);
  const double w = 2 * std::numbers::pi * 477.0, z0 = tool.origin.z;
  // Before it the tool only traverses.
  const auto before = tool.at(start - 1e-5);
  EXPECT_NEAR(before.position.x, x0 + v * (start - 1e-5 - st.lift_end_s), 1e-15);
  EXPECT_EQ(before.position.y, 0.0);
  EXPECT_EQ(before.position.z, z0);
  EXPECT_EQ(before.angle, 0.0);
  EXPECT_EQ(norm(before.velocity - Vec3{v, 0, 0}), 0.0);
  for (const double tau : {0.0, 1e-4, 7.3e-4, 2.1e-3}) {
    const auto s = tool.at(start + tau);
    EXPECT_NEAR(s.position.x, x0 + v * (start + tau - st.lift_end_s), 1e-15) << tau;
    EXPECT_NEAR(s.position.y, 87e-6 * std::sin(w * tau), 1e-17) << tau;
    EXPECT_NEAR(s.position.z, z0 + 5e-6 * std::cos(w * tau), 1e-17) << tau;
    EXPECT_NEAR(s.velocity.x, v, 1e-15);
    EXPECT_NEAR(s.velocity.y, 87e-6 * w * std::cos(w * tau), 1e-13) << tau;
    EXPECT_NEAR(s.velocity.z, -5e-6 * w * std::sin(w * tau), 1e-13) << tau;
    // 60 rpm counter-rotation: one turn a second, the lower surface with the traverse.
    EXPECT_NEAR(s.angle, -2 * std::numbers::pi * tau, 1e-15) << tau;
    EXPECT_NEAR(s.angular_velocity, -2 * std::numbers::pi, 1e-15);
  }
  // The resolved scenario keeps the terms and their start.
  const std::string text = resolved_text_reading_back_to_itself(setup);
  EXPECT_NE(text.find("start_x_mm = 0.2"), std::string::npos) << text;
  EXPECT_NE(text.find("vertical_oscillation"), std::string::npos) << text;
  EXPECT_NE(text.find("phase_deg = 90"), std::string::npos) << text;
}

TEST(SpreadingSetup, AVibratingPlateMovesTheBedAloneAndComesBackToRestForTheAnalysis) {
  const SpreadingSetup setup = build_spreading_setup(
      read_mini({"kinematics.terms=[{type='vertical_oscillation', body='plate', amplitude_um=2, "
                 "frequency_hz=800}]"}));
  const auto& st = setup.stages;
  const auto& plate = setup.bodies[0].motion;
  ASSERT_EQ(setup.bodies[0].name, "bed");
  const double w = 2 * std::numbers::pi * 800.0;
  EXPECT_EQ(norm(plate.at(st.lift_end_s - 1e-6).position), 0.0);
  for (const double tau : {1e-4, 3.3e-4, 1.7e-3}) {
    const auto s = plate.at(st.lift_end_s + tau);
    EXPECT_NEAR(s.position.z, 2e-6 * std::sin(w * tau), 1e-18) << tau;
    EXPECT_NEAR(s.velocity.z, 2e-6 * w * std::cos(w * tau), 1e-14) << tau;
    EXPECT_EQ(s.position.x, 0.0);
    EXPECT_EQ(s.position.y, 0.0);
  }
  // It stops at a zero crossing within half a period of the spread's end, and stays there.
  const auto analysed = plate.at(st.relax_end_s);
  EXPECT_NEAR(analysed.position.z, 0.0, 1e-17);
  EXPECT_EQ(analysed.velocity.z, 0.0);
  EXPECT_NE(plate.at(st.spread_end_s - 1.0 / 800.0).velocity.z, 0.0);
  // The tool does not vibrate; the piston neither.
  EXPECT_EQ(setup.bodies[2].motion.at(st.lift_end_s + 3.3e-4).velocity.z, 0.0);
  EXPECT_EQ(setup.bodies[1].motion.at(st.lift_end_s + 3.3e-4).velocity.z, 0.0);
  EXPECT_NE(error_of({"kinematics.terms=[{type='vertical_oscillation', body='plate', "
                      "amplitude_um=2, frequency_hz=800, phase_deg=90}]"})
                .find("the plate starts from rest"),
            std::string::npos);
  EXPECT_NE(error_of({"kinematics.terms=[{type='transverse_oscillation', body='plate', "
                      "amplitude_mm=0.01, frequency_hz=800}]"})
                .find("vertical_oscillation only"),
            std::string::npos);
}

TEST(SpreadingSetup, MotionTermMistakesNameTheirKeys) {
  EXPECT_NE(error_of({"kinematics.terms=[{amplitude_um=5}]"}).find("kinematics.terms[0].type"),
            std::string::npos)
      << error_of({"kinematics.terms=[{amplitude_um=5}]"});
  EXPECT_NE(error_of({"kinematics.terms=[{type='vertical_oscillation', amplitude_um=100, "
                      "frequency_hz=10}]"})
                .find("less than geometry.gap_um"),
            std::string::npos);
  EXPECT_NE(error_of({"kinematics.terms=[{type='vertical_oscillation', amplitude_um=5, "
                      "frequency_hz=10, amplitude_mm=1}]"})
                .find("amplitude_mm"),
            std::string::npos);
  EXPECT_NE(error_of({"kinematics.terms=[{type='vertical_oscillation', amplitude_um=5}]"})
                .find("frequency_hz"),
            std::string::npos);
  EXPECT_NE(error_of({"kinematics.terms=[{type='vertical_oscillation', amplitude_um=5, "
                      "frequency_hz=10, phase_deg=270}]"})
                .find("a step down into the powder"),
            std::string::npos);
  EXPECT_NE(error_of({"kinematics.terms=[{type='transverse_oscillation', amplitude_mm=0.95, "
                      "frequency_hz=10}]"})
                .find("the transverse amplitudes (1.037 mm in all) must not exceed"),
            std::string::npos);
  // Over the piston the tool has no clearance: a vertical vibration waits until it has passed.
  const std::string pressed =
      setup_error_of({"kinematics.terms=[{type='vertical_oscillation', amplitude_um=5, "
                      "frequency_hz=10}]"});
  EXPECT_NE(pressed.find("would press it into the powder on the piston, which it clears by 0 um"),
            std::string::npos)
      << pressed;
  EXPECT_EQ(setup_error_of({"kinematics.start_x_mm=0.2",
                            "kinematics.terms=[{type='vertical_"
                            "oscillation', amplitude_um=5, frequency_hz=10}]"}),
            "");
  EXPECT_NE(setup_error_of({"kinematics.start_x_mm=0.2",
                            "kinematics.terms=[{type='vertical_oscillation', amplitude_um=60, "
                            "frequency_hz=10}, {type='vertical_oscillation', body='plate', "
                            "amplitude_um=45, frequency_hz=10}]"})
                .find("add up to the gap or more"),
            std::string::npos);
  EXPECT_NE(setup_error_of({"kinematics.start_x_mm=50"})
                .find("kinematics.start_x_mm = 50 mm must lie on the tool's"),
            std::string::npos);
}

// [kinematics.actuator]: the set that needs the least force by default, the tool's axis in place
// of the prescribed oscillation, and its mistakes named by key.
TEST(SpreadingSetup, AnActuatorDrivesTheRollersTransverseOscillation) {
  const SpreadingScenario scenario = read_mini({"kinematics.actuator.roller_length_mm=72"});
  ASSERT_TRUE(scenario.kinematics.actuator);
  // At 477 Hz and 87 um, set A (natural frequency 450 Hz) needs the least force of the sets.
  EXPECT_EQ(scenario.kinematics.actuator->spring_set, "A");
  const SpreadingSetup setup = build_spreading_setup(scenario);
  const dem::MeshWall& tool = setup.bodies[2];
  ASSERT_EQ(tool.name, "tool");
  ASSERT_TRUE(tool.driven);
  EXPECT_DOUBLE_EQ(tool.driven->load_scale, 72.0 / 0.36);
  EXPECT_DOUBLE_EQ(tool.driven->sample_period_s, 1.0 / 8000.0);
  EXPECT_EQ(tool.driven->start_s, setup.stages.kinematics_start_s);
  const double t = setup.stages.kinematics_start_s + 0.3e-3;
  EXPECT_EQ(tool.motion.at(t).position.y, 0.0);  // no prescribed oscillation besides the axis
  EXPECT_NE(resolved_text_reading_back_to_itself(setup).find("spring_set = 'A'"),
            std::string::npos);

  EXPECT_NE(error_of({"kinematics.type='none'", "kinematics.actuator.roller_length_mm=80"})
                .find("key 'kinematics.actuator': drives a transverse oscillation"),
            std::string::npos);
  EXPECT_NE(error_of({"kinematics.actuator.spring_set='Q'"})
                .find("key 'kinematics.actuator.spring_set': 'Q' is not a set of"),
            std::string::npos)
      << error_of({"kinematics.actuator.spring_set='Q'"});
  EXPECT_NE(error_of({"kinematics.actuator.controller_rate_hz=900"})
                .find("must exceed twice the oscillation's frequency (477 Hz)"),
            std::string::npos);
  EXPECT_NE(error_of({"kinematics.actuator.spring_sets_file='nowhere.toml'"})
                .find("key 'kinematics.actuator.spring_sets_file': file not found"),
            std::string::npos);
}

// The vertices' mean: the centre of a roller's segments.
Vec3 centroid(const geometry::TriangleMesh& mesh) {
  Vec3 sum{};
  for (const auto& v : mesh.vertices) sum += v;
  return (1.0 / static_cast<double>(mesh.vertices.size())) * sum;
}

TEST(SpreadingSetup, ARollerWithRunOutTurnsItsCentreAboutTheAxisAndItsGapWithIt) {
  const SpreadingSetup setup = build_spreading_setup(
      read_mini({"kinematics.type=counter_rotation", "kinematics.rpm=600", "tool.runout_um=20"}));
  const auto& st = setup.stages;
  const auto& bed = setup.resolved.bed;
  const PosedBodies posed(setup.bodies, bed.width_m);
  const auto& tool = setup.bodies[2].motion;
  // At the start the centre lies 20 um straight below the axis, and the lowest point at the gap.
  EXPECT_NEAR(lowest_z(posed.at(0.0)[2]), bed.gap_m, 1e-12);
  const Vec3 below = centroid(posed.at(0.0)[2]) - tool.at(0.0).position;
  EXPECT_NEAR(below.x, 0.0, 1e-12);
  EXPECT_NEAR(below.z, -20e-6, 1e-12);
  const double w = 600.0 * 2 * std::numbers::pi / 60.0;
  ASSERT_GT(st.spread_end_s - st.lift_end_s, 0.03);
  for (const double tau : {1e-3, 0.01, 0.025, 0.03}) {  // up to 1.8 rad, within the spread
    const double t = st.lift_end_s + tau;
    const auto state = tool.at(t);
    // The centre has turned with the roller (counter-rotation: -w about +y).
    const Vec3 centre = centroid(posed.at(t)[2]) - state.position;
    const Vec3 expected = motion::rotate({0.0, 0.0, -20e-6}, {0, 1, 0}, -w * tau);
    EXPECT_NEAR(centre.x, expected.x, 1e-12) << tau;
    EXPECT_NEAR(centre.z, expected.z, 1e-12) << tau;
    // The gap follows: 20 um (1 - cos w t) above the smallest, within the facets' 1.6 um sagitta.
    EXPECT_NEAR(lowest_z(posed.at(t)[2]) - state.position.z + tool.at(0.0).position.z,
                bed.gap_m + 20e-6 * (1.0 - std::cos(w * tau)), 1.6e-6)
        << tau;
  }
  EXPECT_NE(error_of({"tool.runout_um=2000"}).find("tool.runout_um"), std::string::npos);
  EXPECT_NE(error_of({"tool.type=cylinder", "tool.runout_um=20"}).find("tool.runout_um"),
            std::string::npos);  // the analytic cylinder has none
}

// tool.roughness_ra_um: the roller's highest asperity below it sets the gap; the resolved
// scenario keeps the roughness; a correlation length is required, and one too short for the mesh
// is refused naming its key.
TEST(SpreadingSetup, ARoughRollerStandsOnItsLowestAsperityAtTheGap) {
  const std::vector<std::string> rough{"tool.roughness_ra_um=2.7",
                                       "tool.roughness_correlation_um=250"};
  const SpreadingSetup setup = build_spreading_setup(read_mini(rough));
  const auto& bed = setup.resolved.bed;
  const PosedBodies posed(setup.bodies, bed.width_m);
  const geometry::TriangleMesh roller = posed.at(0.0)[2];
  EXPECT_GT(roller.size(), 250u * 4);
  EXPECT_NEAR(lowest_z(roller), bed.gap_m, 1e-12);
  // The axis stands higher than a smooth roller's by the asperity under it: above the nominal
  // radius (1.4 um for this seed), less than the field's largest deviation (under 4 sigma, 5 Ra).
  const double axis_rise = setup.bodies[2].motion.at(0.0).position.z -
                           build_spreading_setup(read_mini()).bodies[2].motion.at(0.0).position.z;
  EXPECT_GT(axis_rise, 0.0);
  EXPECT_LT(axis_rise, 5 * 2.7e-6);
  EXPECT_NE(resolved_text_reading_back_to_itself(setup).find("roughness_correlation_um = 250"),
            std::string::npos);
  EXPECT_NE(error_of({"tool.roughness_ra_um=2.7"}).find("tool.roughness_correlation_um"),
            std::string::npos);
  EXPECT_NE(setup_error_of({"tool.roughness_ra_um=2.7", "tool.roughness_correlation_um=10"})
                .find("tool.roughness_correlation_um = 10 needs"),
            std::string::npos);
}

TEST(SpreadingSetup, ARaisedPlateEdgeStandsAboveTheBedAndStepsDownBeforeTheWindow) {
  const SpreadingSetup setup = build_spreading_setup(
      read_mini({"geometry.edge_height_um=20", "geometry.edge_length_mm=0.1"}));
  const auto& bed_index =
      *std::get<std::shared_ptr<const geometry::MeshIndex>>(setup.bodies[0].surface);
  const auto surface_below = [&](double x_mm) {
    const auto hit = bed_index.closest({x_mm * 1e-3, 0.2e-3, 45e-6}, bed_index.query_radius());
    return hit ? hit->point : Vec3{1, 1, 1};
  };
  EXPECT_NEAR(surface_below(0.05).z, 20e-6, 1e-15);  // on the edge
  EXPECT_NEAR(surface_below(0.3).z, 0.0, 1e-15);     // on the bed beyond it
  // Just past the step the nearest surface is its face, at x = 0.1 mm.
  const Vec3 step = surface_below(0.101);
  EXPECT_NEAR(step.x, 0.1e-3, 1e-15);
  EXPECT_LE(step.z, 20e-6);
  const std::string text = resolved_text_reading_back_to_itself(setup);
  EXPECT_NE(text.find("edge_height_um = 20"), std::string::npos) << text;
  EXPECT_NE(error_of({"geometry.edge_height_um=20"}).find("geometry.edge_length_mm"),
            std::string::npos);
  EXPECT_NE(error_of({"geometry.edge_height_um=20", "geometry.edge_length_mm=0.3"})
                .find("must end before the evaluation window"),
            std::string::npos);
  EXPECT_NE(error_of({"geometry.edge_height_um=100"}).find("less than gap_um"), std::string::npos);
}

TEST(SpreadingSetup, PowderFallingOffTheBedsFarEndIsPushedAwayFromTheBedNotUpThroughIt) {
  const SpreadingSetup setup = build_spreading_setup(read_mini());
  const auto& bed = std::get<0>(setup.bodies[0].surface);
  const double length = setup.resolved.bed.bed_length_m, r = 10e-6,
               y = 0.5 * setup.resolved.bed.width_m;
  // Just under the substrate's level and a little back over the bed: out through the end face.
  const auto under_the_rim = dem::surface_contact(*bed, {length - 1e-6, y, -5e-6}, r);
  ASSERT_TRUE(under_the_rim);
  EXPECT_NEAR(under_the_rim->centre_distance, -1e-6, 1e-12);
  EXPECT_NEAR(under_the_rim->normal.x, -1.0, 1e-12);
  // Beside the end face on its way down: pushed away from it, horizontally.
  const auto beside =
      dem::surface_contact(*bed, {length + 0.5 * r, y, -0.5 * setup.reservoir_depth_m}, r);
  ASSERT_TRUE(beside);
  EXPECT_NEAR(beside->centre_distance, 0.5 * r, 1e-12);
  EXPECT_NEAR(beside->normal.x, -1.0, 1e-12);
  EXPECT_NEAR(beside->normal.z, 0.0, 1e-12);
}

TEST(SpreadingSetup, ImpossibleSetUpsNameTheirKeys) {
  EXPECT_NE(setup_error_of({"geometry.width_mm=0.2"}).find("geometry.width_mm"), std::string::npos);
  EXPECT_NE(
      setup_error_of({"geometry.reservoir_length_mm=0.05"}).find("geometry.reservoir_length_mm"),
      std::string::npos);
  EXPECT_NE(setup_error_of({"simulation.time_step_s=1e-5"}).find("simulation.time_step_s"),
            std::string::npos);
}

// tests/data/spreading_layers.toml: three layers, the plate lowering by 50 um and the piston
// rising by a 60 um dose between them.
SpreadingSetup layered_setup(const std::vector<std::string>& overrides = {}) {
  ConfigDocument document = ConfigDocument::from_file(
      std::filesystem::path(build_info::source_dir) / "tests" / "data" / "spreading_layers.toml");
  for (const auto& o : overrides) document.apply_override(o);
  return build_spreading_setup(read_spreading_scenario(document));
}

TEST(SpreadingSetup, EachLaterLayerLowersThePlateReturnsTheToolAndLiftsADose) {
  const SpreadingSetup setup = layered_setup();
  const auto& st = setup.stages;
  const std::vector<LayerStages> layers = every_layer(st);
  ASSERT_EQ(layers.size(), 3u);
  const double thickness = 50e-6, dose = 60e-6, clearance = 1e-3;
  const double spread = st.spread_end_s - st.lift_end_s;
  EXPECT_EQ(stage_at(st, st.relax_end_s), "return 2");
  EXPECT_EQ(stage_at(st, layers[1].lift_start_s), "lift 2");
  EXPECT_EQ(stage_at(st, layers[1].lift_end_s), "spread 2");
  EXPECT_EQ(stage_at(st, layers[2].spread_end_s), "relax 3");
  EXPECT_EQ(stage_at(st, st.end_s()), "analyse");

  ASSERT_EQ(setup.bodies.size(), 4u);  // bed (walls and frame), piston, tool, plate
  ASSERT_EQ(setup.bodies[3].name, "plate");
  const auto& bed = setup.resolved.bed;
  const PosedBodies posed(setup.bodies, bed.width_m);
  const auto& tool = setup.bodies[2].motion;
  const auto& plate = setup.bodies[3].motion;
  const auto& piston = setup.bodies[1].motion;
  const motion::BodyState start = tool.at(st.lift_end_s);
  const auto piston_top = [&](double t) { return highest_z(posed.at(t)[1]); };
  EXPECT_EQ(setup.analysis.window.substrate_z, setup.plate_levels_m.back());
  for (std::size_t k = 0; k < layers.size(); ++k) {
    const LayerStages& l = layers[k];
    SCOPED_TRACE("layer " + std::to_string(k + 1));
    const double level = -thickness * static_cast<double>(k);
    EXPECT_NEAR(setup.plate_levels_m[k], level, 1e-15);
    EXPECT_NEAR(l.spread_end_s - l.lift_end_s, spread, 1e-12);
    // The plate stands still at its level from the lift to the relax's end.
    for (const double t :
         {l.lift_start_s, l.lift_end_s, 0.5 * (l.lift_end_s + l.spread_end_s), l.relax_end_s}) {
      EXPECT_NEAR(plate.at(t).position.z, level, 1e-15) << t;
      EXPECT_EQ(plate.at(t).velocity.z, 0.0) << t;
    }
    // The tool is back at its start, its lowest point at the gap, when the dose is lifted, and
    // oscillates only while it spreads.
    EXPECT_NEAR(tool.at(l.lift_end_s).position.x, start.position.x, 1e-12);
    EXPECT_NEAR(tool.at(l.lift_end_s).position.z, start.position.z, 1e-12);
    EXPECT_NEAR(lowest_z(posed.at(l.lift_end_s)[2]), bed.gap_m, 1e-12);
    EXPECT_NEAR(tool.at(l.spread_end_s).position.x, *setup.resolved.stages.tool_stop_x_m, 1e-12);
    EXPECT_NE(tool.at(l.lift_end_s + 3e-4).velocity.y, 0.0);
    EXPECT_EQ(tool.at(l.relax_end_s).velocity.y, 0.0);
    // The first lift stops two doses short of the gap, each later one rises by a dose.
    EXPECT_NEAR(piston_top(l.lift_end_s), bed.gap_m - dose * static_cast<double>(2 - k), 1e-12);
    EXPECT_EQ(piston.at(l.lift_end_s).velocity.z, 0.0);
    if (k == 0) continue;
    // Between layers: the plate goes down by the thickness while the tool, a millimetre up,
    // goes back over the bed, the piston still.
    const double from = layers[k - 1].relax_end_s, to = l.lift_start_s;
    const double middle = 0.5 * (from + to);
    EXPECT_NEAR(plate.at(middle).position.z, level + 0.5 * thickness, 1e-12);
    EXPECT_LT(plate.at(middle).velocity.z, 0.0);
    EXPECT_NEAR(tool.at(middle).position.z, start.position.z + clearance, 1e-12);
    EXPECT_LT(tool.at(middle).velocity.x, 0.0);
    EXPECT_EQ(tool.at(middle).velocity.y, 0.0);
    EXPECT_NEAR(piston_top(middle), piston_top(from), 1e-15);
    // The dose's lift: peak acceleration 2 g, but at least 5 ms (a 60 um dose would take 3.9).
    EXPECT_NEAR(l.lift_end_s - to, 5e-3, 1e-12);
  }
}

TEST(SpreadingSetup, MultiLayerSetUpsThatCannotWorkNameTheirKeys) {
  // The mini's 1,000 particles stand at most 163 um tall in the reservoir: less than the two
  // default doses (133 um each) the first lift holds back.
  const std::string short_of_powder = setup_error_of({"spreading.layers=3"});
  EXPECT_NE(short_of_powder.find("spreading.dose_um"), std::string::npos) << short_of_powder;
  EXPECT_NE(short_of_powder.find("powder.particles = 1000"), std::string::npos) << short_of_powder;
  EXPECT_EQ(setup_error_of({"spreading.layers=3", "powder.particles=4000"}), "");
  const std::string driven = setup_error_of({"spreading.layers=2", "powder.particles=4000",
                                             "kinematics.actuator.controller_rate_hz=8000"});
  EXPECT_NE(driven.find("spreading.layers = 2 must be 1"), std::string::npos) << driven;
  EXPECT_NE(error_of({"spreading.layers=0"}).find("spreading.layers"), std::string::npos);
  EXPECT_NE(error_of({"spreading.dose_um=-5"}).find("spreading.dose_um"), std::string::npos);
  // One layer: the bed stays one body and the resolved scenario has no layer keys.
  const SpreadingSetup single = build_spreading_setup(read_mini());
  EXPECT_EQ(single.bodies.size(), 3u);
  EXPECT_FALSE(single.resolved.stages.dose_m.has_value());
}

}  // namespace
}  // namespace spreadsim::process
