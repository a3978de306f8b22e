// Explicit scenarios: reading and validation (defaults, paths, errors naming keys), the resolved
// round trip, running into a run folder that appears only when complete, and the CLI.
#include <gtest/gtest.h>
#include "scratch_folder.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "core/error.hpp"
#include "dem/material.hpp"
#include "io/particle_table.hpp"
#include "process/explicit_scenario.hpp"
#include "process/run_scenario.hpp"

namespace spreadsim::process {
namespace {

namespace fs = std::filesystem;

constexpr double kDiameter = 30e-6;

const char* const kDomain =
    "[domain]\n"
    "min_m = [0.0, 0.0, 0.0]\n"
    "max_m = [1e-3, 1e-3, 1e-3]\n";

// Two particles far apart: one at rest, one moving along +x.
const char* const kParticles =
    "id,x,y,z,diameter,vx,vy,vz\n"
    "1,2e-4,5e-4,5e-4,30e-6,0,0,0\n"
    "2,8e-4,5e-4,5e-4,30e-6,1.0,0,0\n";

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool mentions(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

double stable_step_for(double diameter, double density = 4430.0, double stiffness = 0.34) {
  const double mass = density * std::numbers::pi / 6.0 * diameter * diameter * diameter;
  return 0.75 * 0.22 * std::sqrt(mass / stiffness);
}

class Scenario : public test::ScratchFolderTest {
 protected:
  // A scenario file named `name` in the test folder, with particles.csv beside it.
  fs::path write_scenario(const std::string& body, const std::string& name = "scenario.toml",
                          const std::string& particles = kParticles) const {
    write("particles.csv", particles);
    return write(name, body);
  }
  static std::string basic(const std::string& extra = "") {
    return std::string(kDomain) +
           "\n[simulation]\n"
           "duration_s = 1e-5\n" +
           extra + "\n[particles]\nfile = \"particles.csv\"\n";
  }
  static ExplicitScenario read(const fs::path& file) {
    ConfigDocument doc = ConfigDocument::from_file(file);
    return read_explicit_scenario(doc);
  }
  // The ConfigError that reading `file` throws.
  static ConfigError error_reading(const fs::path& file) {
    try {
      read(file);
    } catch (const ConfigError& e) {
      return e;
    }
    ADD_FAILURE() << "expected a ConfigError reading " << file << ":\n" << read_text(file);
    return ConfigError("", 0, "", "");
  }
  // Entries of `folder` whose name contains `part`.
  static int entries_containing(const fs::path& folder, const std::string& part) {
    int count = 0;
    for (const auto& entry : fs::directory_iterator(folder))
      count += mentions(entry.path().filename().string(), part);
    return count;
  }
};

TEST_F(Scenario, DefaultsComeFromTheMaterialTable) {
  const ExplicitScenario sc = read(write_scenario(basic()));
  EXPECT_EQ(sc.name, "scenario");
  const dem::Material& m = sc.simulation.material;
  EXPECT_DOUBLE_EQ(m.density_kg_m3, 4430.0);
  EXPECT_DOUBLE_EQ(m.poisson_ratio, 0.342);
  EXPECT_DOUBLE_EQ(m.normal_stiffness_n_m, 0.34);
  EXPECT_DOUBLE_EQ(m.restitution, 0.4);
  EXPECT_DOUBLE_EQ(m.friction, 0.8);
  EXPECT_DOUBLE_EQ(m.rolling_friction, 0.07);
  EXPECT_EQ(m.rolling_model, dem::RollingModel::coulomb);
  EXPECT_DOUBLE_EQ(m.surface_energy_j_m2, 0.64e-3);
  EXPECT_DOUBLE_EQ(m.hamaker_j, 40e-20);
  EXPECT_TRUE(m.tension_cutoff);
  EXPECT_EQ(sc.simulation.gravity, (Vec3{0.0, 0.0, -9.81}));
  EXPECT_FALSE(sc.simulation.allow_unstable_time_step);
  EXPECT_EQ(sc.simulation.domain.min, (Vec3{0, 0, 0}));
  EXPECT_EQ(sc.simulation.domain.max, (Vec3{1e-3, 1e-3, 1e-3}));
  for (bool p : sc.simulation.domain.periodic) EXPECT_FALSE(p);
  EXPECT_DOUBLE_EQ(sc.duration_s, 1e-5);
  // The default step is the stable one of the smallest particle (about 2.2 us here).
  EXPECT_NEAR(sc.simulation.time_step, stable_step_for(kDiameter),
              1e-12 * stable_step_for(kDiameter));
  EXPECT_GT(sc.simulation.time_step, 1e-6);
  EXPECT_LT(sc.simulation.time_step, 5e-6);
  EXPECT_DOUBLE_EQ(sc.simulation.neighbours.skin, 0.25 * kDiameter);
  EXPECT_TRUE(sc.walls.empty());
  EXPECT_EQ(sc.output.final_state_csv, "final.csv");
  EXPECT_FALSE(sc.output.frames_every_s.has_value());
  ASSERT_EQ(sc.particles.size(), 2u);
  EXPECT_EQ(sc.particles[1].velocity, (Vec3{1.0, 0.0, 0.0}));

  const dem::ParticleStore store = sc.particle_store();
  ASSERT_EQ(store.size(), 2u);
  EXPECT_DOUBLE_EQ(store.radius[0], 0.5 * kDiameter);
  EXPECT_NEAR(store.mass[0], 4430.0 * std::numbers::pi / 6.0 * std::pow(kDiameter, 3),
              1e-12 * store.mass[0]);
}

TEST_F(Scenario, ExplicitValuesOverrideDefaults) {
  const ExplicitScenario sc = read(write_scenario(
      basic("time_step_s = 1e-6\ngravity_m_s2 = [0, 0, 0]\nneighbour_skin_m = 5e-6\n") +
      "[material]\n"
      "density_kg_m3 = 8000\n"
      "restitution = 0.9\n"
      "rolling_model = \"viscous\"\n"
      "surface_energy_j_m2 = 0.0\n"
      "[output]\n"
      "final_state_csv = \"end.csv\"\n"
      "frames_every_s = 2e-6\n"));
  EXPECT_DOUBLE_EQ(sc.simulation.material.density_kg_m3, 8000.0);
  EXPECT_DOUBLE_EQ(sc.simulation.material.restitution, 0.9);
  EXPECT_EQ(sc.simulation.material.rolling_model, dem::RollingModel::viscous);
  EXPECT_DOUBLE_EQ(sc.simulation.material.surface_energy_j_m2, 0.0);
  EXPECT_DOUBLE_EQ(sc.simulation.time_step, 1e-6);
  EXPECT_EQ(sc.simulation.gravity, Vec3{});
  EXPECT_DOUBLE_EQ(sc.simulation.neighbours.skin, 5e-6);
  EXPECT_EQ(sc.output.final_state_csv, "end.csv");
  ASSERT_TRUE(sc.output.frames_every_s.has_value());
  EXPECT_DOUBLE_EQ(*sc.output.frames_every_s, 2e-6);
}

TEST_F(Scenario, ParticleFileIsRelativeToTheScenarioFolder) {
  write("inputs/grains.csv", kParticles);
  const fs::path file =
      write("cases/one/case.toml", std::string(kDomain) +
                                       "[simulation]\nduration_s = 1e-5\n"
                                       "[particles]\nfile = \"../../inputs/grains.csv\"\n");
  // The working directory is elsewhere; the path must still resolve against the file's folder.
  const fs::path cwd = fs::current_path();
  fs::current_path(dir_ / "cases");
  ExplicitScenario sc;
  EXPECT_NO_THROW(sc = read(file));
  fs::current_path(cwd);
  EXPECT_EQ(sc.name, "case");
  ASSERT_EQ(sc.particles.size(), 2u);
  EXPECT_TRUE(fs::equivalent(sc.particles_file, dir_ / "inputs" / "grains.csv"));
}

TEST_F(Scenario, MissingParticleFileNamesTheKey) {
  const fs::path file =
      write("scenario.toml",
            std::string(kDomain) +
                "[simulation]\nduration_s = 1e-5\n[particles]\nfile = \"nowhere.csv\"\n");
  const ConfigError e = error_reading(file);
  EXPECT_EQ(e.key(), "particles.file");
  EXPECT_EQ(e.line(), 7);
  EXPECT_TRUE(mentions(e.what(), "particles.file")) << e.what();
  EXPECT_TRUE(mentions(e.what(), "nowhere.csv")) << e.what();
  EXPECT_TRUE(mentions(e.what(), file.string())) << e.what();

  // No [particles] table at all.
  const fs::path bare =
      write("bare.toml", std::string(kDomain) + "[simulation]\nduration_s = 1e-5\n");
  EXPECT_EQ(error_reading(bare).key(), "particles.file");
}

TEST_F(Scenario, BadParticleFileNamesTheKeyAndTheCsvLine) {
  const fs::path file =
      write_scenario(basic(), "scenario.toml",
                     "id,x,y,z,diameter\n1,2e-4,5e-4,5e-4,30e-6\n1,3e-4,5e-4,5e-4,30e-6\n");
  const ConfigError e = error_reading(file);
  EXPECT_EQ(e.key(), "particles.file");
  EXPECT_TRUE(mentions(e.what(), "particles.csv:3")) << e.what();
  EXPECT_TRUE(mentions(e.what(), "duplicate")) << e.what();
}

TEST_F(Scenario, RestitutionAboveOneNamesTheKeyAndLine) {
  const fs::path file = write_scenario(basic() + "[material]\nfriction = 0.5\nrestitution = 1.5\n");
  const ConfigError e = error_reading(file);
  EXPECT_EQ(e.key(), "material.restitution");
  EXPECT_EQ(e.line(), 12);
  EXPECT_TRUE(mentions(e.what(), file.string() + ":12")) << e.what();
  EXPECT_TRUE(mentions(e.what(), "material.restitution")) << e.what();
}

TEST_F(Scenario, OtherImpossibleValues) {
  EXPECT_EQ(error_reading(write_scenario(basic() + "[material]\ndensity_kg_m3 = -1\n")).key(),
            "material.density_kg_m3");
  EXPECT_EQ(
      error_reading(write_scenario(basic() + "[material]\nrolling_model = \"sticky\"\n")).key(),
      "material.rolling_model");
  // The final state may not take the place of the run's own files, nor be the folder itself.
  for (const char* name :
       {"../x.csv", ".", "metrics.json", "checkpoint.bin", "scenario.toml", "packing_field.csv"})
    EXPECT_EQ(
        error_reading(write_scenario(basic() + "[output]\nfinal_state_csv = \"" + name + "\"\n"))
            .key(),
        "output.final_state_csv")
        << name;
  EXPECT_EQ(error_reading(write_scenario(basic() + "[output]\nframes_every_s = 0\n")).key(),
            "output.frames_every_s");
  EXPECT_EQ(error_reading(write_scenario(std::string(kDomain) +
                                         "[simulation]\nduration_s = -1\n"
                                         "[particles]\nfile = \"particles.csv\"\n"))
                .key(),
            "simulation.duration_s");
  EXPECT_EQ(error_reading(write_scenario("[domain]\nmin_m = [0, 0, 0]\nmax_m = [1e-3, 0, 1e-3]\n"
                                         "[simulation]\nduration_s = 1e-5\n"
                                         "[particles]\nfile = \"particles.csv\"\n"))
                .key(),
            "domain.max_m");
}

TEST_F(Scenario, UnknownKeysAreRejected) {
  const ConfigError e = error_reading(write_scenario(basic() + "[material]\nrestitutoin = 0.5\n"));
  EXPECT_EQ(e.key(), "material.restitutoin");
  EXPECT_EQ(e.line(), 11);
  EXPECT_TRUE(mentions(e.what(), "unknown key")) << e.what();

  const ConfigError top =
      error_reading(write_scenario(basic() + "[outptu]\nframes_every_s = 1e-6\n"));
  EXPECT_EQ(top.key(), "outptu.frames_every_s");

  const ConfigError wall = error_reading(write_scenario(
      basic() + "[[walls]]\npoint_m = [0, 0, 0]\nnormal = [0, 0, 1]\nfrictoin = 0.3\n"));
  EXPECT_EQ(wall.key(), "walls[0].frictoin");
  EXPECT_EQ(wall.line(), 13);
}

TEST_F(Scenario, WallsAreReadAndNormalised) {
  const ExplicitScenario sc =
      read(write_scenario(
          basic() + "[material]\nfriction = 0.6\n"
                    "[[walls]]\npoint_m = [0, 0, 0]\nnormal = [0, 0, 2]\n"
                    "[[walls]]\ntype = \"plane\"\npoint_m = [0, 0, 1e-3]\nnormal = [0, 0, -1]\n"
                    "velocity_m_s = [0.05, 0, 0]\nfriction = 0.2\nsurface_energy_factor = 0.5\n"));
  ASSERT_EQ(sc.walls.size(), 2u);
  EXPECT_EQ(sc.walls[0].normal, (Vec3{0, 0, 1}));
  EXPECT_DOUBLE_EQ(sc.walls[0].friction, 0.6);  // the material's friction by default
  EXPECT_DOUBLE_EQ(sc.walls[0].surface_energy_factor, 1.0);
  EXPECT_EQ(sc.walls[0].velocity, Vec3{});
  EXPECT_EQ(sc.walls[1].point, (Vec3{0, 0, 1e-3}));
  EXPECT_EQ(sc.walls[1].normal, (Vec3{0, 0, -1}));
  EXPECT_EQ(sc.walls[1].velocity, (Vec3{0.05, 0, 0}));
  EXPECT_DOUBLE_EQ(sc.walls[1].friction, 0.2);
  EXPECT_DOUBLE_EQ(sc.walls[1].surface_energy_factor, 0.5);

  EXPECT_EQ(error_reading(
                write_scenario(basic() + "[[walls]]\npoint_m = [0, 0, 0]\nnormal = [0, 0, 0]\n"))
                .key(),
            "walls[0].normal");
  EXPECT_EQ(
      error_reading(write_scenario(basic() + "[[walls]]\ntype = \"cylinder\"\npoint_m = [0, 0, 0]\n"
                                             "normal = [0, 0, 1]\n"))
          .key(),
      "walls[0].type");
  EXPECT_EQ(error_reading(write_scenario(basic() + "[[walls]]\nnormal = [0, 0, 1]\n")).key(),
            "walls[0].point_m");
}

TEST_F(Scenario, TimeStepAboveTheStableStepIsAnError) {
  const double stable = stable_step_for(kDiameter);
  ASSERT_GT(1e-5, stable);
  const ConfigError e = error_reading(write_scenario(basic("time_step_s = 1e-5\n")));
  EXPECT_EQ(e.key(), "simulation.time_step_s");
  EXPECT_EQ(e.line(), 7);
  const std::string what = e.what();
  EXPECT_TRUE(mentions(what, "stable")) << what;
  EXPECT_TRUE(mentions(what, "allow_unstable_time_step")) << what;
  // Both the user's step and the stable one appear, in that order, as numbers.
  const std::regex numbers(R"(([0-9.eE+-]+) s exceeds the stable step ([0-9.eE+-]+) s)");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(what, match, numbers)) << what;
  EXPECT_NEAR(std::stod(match[1]), 1e-5, 1e-3 * 1e-5) << what;
  const double shown_stable = std::stod(match[2]);
  EXPECT_GT(shown_stable, 0.0) << what;
  EXPECT_LT(shown_stable, 1e-5) << what;

  // A step at or below the stable one is fine.
  EXPECT_DOUBLE_EQ(read(write_scenario(basic("time_step_s = 1e-6\n"))).simulation.time_step, 1e-6);
}

// The message prints both steps with std::to_string (six decimals), so micro-second steps lose
// their digits ("0.000002 s"); the stable step should keep a few significant figures.
TEST_F(Scenario, UnstableStepMessageKeepsSignificantDigits) {
  const double stable = stable_step_for(kDiameter);
  const ConfigError e = error_reading(write_scenario(basic("time_step_s = 1e-5\n")));
  const std::regex numbers(R"(exceeds the stable step ([0-9.eE+-]+) s)");
  std::smatch match;
  const std::string what = e.what();
  ASSERT_TRUE(std::regex_search(what, match, numbers)) << what;
  EXPECT_NEAR(std::stod(match[1]), stable, 0.01 * stable) << what;
}

TEST_F(Scenario, UnstableTimeStepCanBeForced) {
  const ExplicitScenario sc =
      read(write_scenario(basic("time_step_s = 1e-5\nallow_unstable_time_step = true\n")));
  EXPECT_TRUE(sc.simulation.allow_unstable_time_step);
  EXPECT_DOUBLE_EQ(sc.simulation.time_step, 1e-5);
}

TEST_F(Scenario, ParticleOutsideTheDomainIsAnError) {
  const ConfigError e = error_reading(
      write_scenario(basic(), "scenario.toml",
                     "id,x,y,z,diameter\n1,2e-4,5e-4,5e-4,30e-6\n17,2e-3,5e-4,5e-4,30e-6\n"));
  EXPECT_EQ(e.key(), "particles.file");
  EXPECT_TRUE(mentions(e.what(), "particle 17")) << e.what();
  EXPECT_TRUE(mentions(e.what(), "outside the domain")) << e.what();
}

TEST_F(Scenario, PeriodicBoxTooShortNamesDomainPeriodic) {
  const std::string particles = "id,x,y,z,diameter\n1,5e-5,5e-4,5e-4,30e-6\n";
  const ConfigError e = error_reading(
      write_scenario("[domain]\nmin_m = [0, 0, 0]\nmax_m = [1e-4, 1e-3, 1e-3]\n"
                     "periodic = [true, false, false]\n"
                     "[simulation]\nduration_s = 1e-5\n[particles]\nfile = \"particles.csv\"\n",
                     "scenario.toml", particles));
  EXPECT_EQ(e.key(), "domain.periodic");
  EXPECT_EQ(e.line(), 4);
  EXPECT_TRUE(mentions(e.what(), "along x")) << e.what();

  // The same box, periodic along a long axis only, is fine.
  const ExplicitScenario sc = read(
      write_scenario("[domain]\nmin_m = [0, 0, 0]\nmax_m = [1e-4, 1e-3, 1e-3]\n"
                     "periodic = [false, true, false]\n"
                     "[simulation]\nduration_s = 1e-5\n[particles]\nfile = \"particles.csv\"\n",
                     "scenario.toml", particles));
  EXPECT_TRUE(sc.simulation.domain.periodic[1]);
}

TEST_F(Scenario, HertzMindlinIsReadWithItsModulusAndRoundTrips) {
  const ExplicitScenario hertz = read(
      write_scenario(basic() + "[material]\nnormal_model = \"hertz\"\nyoungs_modulus_pa = 2e9\n"));
  const dem::Material& m = hertz.simulation.material;
  EXPECT_EQ(m.normal_model, dem::NormalModel::hertz);
  EXPECT_EQ(m.tangential_model, dem::TangentialModel::mindlin);  // follows the normal law
  EXPECT_EQ(m.youngs_modulus_pa, 2e9);
  const double mass = 4430.0 * std::numbers::pi / 6.0 * 30e-6 * 30e-6 * 30e-6;
  EXPECT_NEAR(hertz.simulation.time_step, dem::default_time_step(m, mass),
              1e-12 * hertz.simulation.time_step);
  const fs::path copy = dir_ / "resolved.toml";
  {
    std::ofstream out(copy);
    out << hertz.resolved() << "\n";
  }
  EXPECT_EQ(read(copy).resolved(), hertz.resolved());
  const ExplicitScenario mixed =
      read(write_scenario(basic() + "[material]\nnormal_model = \"hertz\"\ntangential_model = "
                                    "\"linear\"\nyoungs_modulus_pa = 2e9\n"));
  EXPECT_EQ(mixed.simulation.material.tangential_model, dem::TangentialModel::linear);
}

TEST_F(Scenario, HertzWithoutModulusOrWithZeroRestitutionNamesTheKey) {
  const ConfigError missing =
      error_reading(write_scenario(basic() + "[material]\nnormal_model = \"hertz\"\n"));
  EXPECT_EQ(missing.key(), "material.youngs_modulus_pa");
  EXPECT_EQ(
      error_reading(write_scenario(basic() + "[material]\ntangential_model = \"mindlin\"\n")).key(),
      "material.youngs_modulus_pa");
  EXPECT_EQ(error_reading(write_scenario(basic() + "[material]\nnormal_model = \"hertz\"\n"
                                                   "youngs_modulus_pa = -1\n"))
                .key(),
            "material.youngs_modulus_pa");
  const ConfigError dead = error_reading(write_scenario(
      basic() +
      "[material]\nnormal_model = \"hertz\"\nyoungs_modulus_pa = 1e9\nrestitution = 0\n"));
  EXPECT_EQ(dead.key(), "material.restitution");
  EXPECT_EQ(error_reading(write_scenario(basic() + "[material]\nnormal_model = \"jkr\"\n")).key(),
            "material.normal_model");
}

TEST_F(Scenario, AWallOfItsOwnMaterialHasThePairsConstantsAndRoundTrips) {
  const ExplicitScenario sc =
      read(write_scenario(
          basic() + "[materials.ptfe]\nfriction = 0.05\nsurface_energy_j_m2 = 0.01e-3\n"
                    "[[material_pairs]]\nmaterials = [\"ptfe\", \"powder\"]\nrestitution = 0.2\n"
                    "[[walls]]\npoint_m = [0, 0, 0]\nnormal = [0, 0, 1]\nmaterial = \"ptfe\"\n"
                    "[[walls]]\npoint_m = [0, 0, 1e-3]\nnormal = [0, 0, -1]\n"));
  ASSERT_EQ(sc.walls.size(), 2u);
  ASSERT_TRUE(sc.walls[0].contact);
  EXPECT_FALSE(sc.walls[1].contact);
  dem::Material ptfe = sc.simulation.material;
  ptfe.friction = 0.05;
  ptfe.surface_energy_j_m2 = 0.01e-3;
  dem::PairValues pair;
  pair.restitution = 0.2;
  const dem::ContactParameters expected =
      dem::derive_pair_parameters(sc.simulation.material, ptfe, pair);
  EXPECT_EQ(sc.walls[0].contact->friction, expected.friction);
  EXPECT_EQ(sc.walls[0].contact->damping_factor, expected.damping_factor);
  EXPECT_EQ(sc.walls[0].contact->surface_energy, expected.surface_energy);
  const fs::path copy = dir_ / "resolved.toml";
  {
    std::ofstream out(copy);
    out << sc.resolved() << "\n";
  }
  EXPECT_EQ(read(copy).resolved(), sc.resolved());
  EXPECT_EQ(
      error_reading(write_scenario(basic() + "[[walls]]\npoint_m = [0, 0, 0]\nnormal = [0, 0, 1]\n"
                                             "material = \"ptfe\"\n"))
          .key(),
      "walls[0].material");
}

TEST_F(Scenario, ResolvedTableRoundTrips) {
  const ExplicitScenario first = read(write_scenario(
      basic("neighbour_skin_m = 6e-6\nresort_every_builds = 5\n") +
      "[material]\nrestitution = 0.55\nrolling_model = \"none\"\nhamaker_j = 1.234567890123e-19\n"
      "[[walls]]\npoint_m = [0, 0, 0]\nnormal = [0, 0, 2]\nvelocity_m_s = [0.1, 0, 0]\n"
      "[output]\nframes_every_s = 3e-6\n"));
  const toml::table resolved = first.resolved();
  // Every default is filled in.
  EXPECT_TRUE(resolved.at_path("simulation.time_step_s").is_floating_point());
  EXPECT_TRUE(resolved.at_path("material.density_kg_m3").is_floating_point());
  EXPECT_TRUE(resolved.at_path("material.friction").is_floating_point());
  EXPECT_EQ(resolved.at_path("material.rolling_model").value_or(std::string()), "none");
  EXPECT_TRUE(fs::path(resolved.at_path("particles.file").value_or(std::string())).is_absolute());

  // Written to another folder and read again: the same scenario.
  const fs::path copy = dir_ / "elsewhere" / "resolved.toml";
  fs::create_directories(copy.parent_path());
  {
    std::ofstream out(copy);
    out << resolved << "\n";
  }
  const ExplicitScenario second = read(copy);
  EXPECT_EQ(second.resolved(), resolved) << "first:\n"
                                         << resolved << "\nsecond:\n"
                                         << second.resolved();
  EXPECT_EQ(second.simulation.time_step, first.simulation.time_step);
  EXPECT_EQ(second.walls.at(0).normal, first.walls.at(0).normal);
  EXPECT_EQ(second.simulation.material.hamaker_j, 1.234567890123e-19);
  EXPECT_EQ(second.particles.size(), first.particles.size());
}

// read_wall divides every normal by its norm, and the norm of an already normalised oblique
// normal such as (0, 1, 1) / sqrt(2) is not exactly 1, so reading the resolved table again
// changes the last bit of the normal: resolved() is not a fixed point for oblique walls.
TEST_F(Scenario, ResolvedTableRoundTripsWithObliqueWall) {
  const ExplicitScenario first =
      read(write_scenario(basic() + "[[walls]]\npoint_m = [0, 0, 0]\nnormal = [0, 1, 1]\n"));
  const fs::path copy = dir_ / "resolved.toml";
  {
    std::ofstream out(copy);
    out << first.resolved() << "\n";
  }
  const ExplicitScenario second = read(copy);
  EXPECT_EQ(second.walls.at(0).normal, first.walls.at(0).normal);
  EXPECT_EQ(second.resolved(), first.resolved());
}

TEST_F(Scenario, RunWritesMetricsScenarioAndFinalState) {
  const fs::path file = write_scenario(basic("time_step_s = 1e-6\n"));
  const ExplicitScenario sc = read(file);
  const fs::path out = dir_ / "runs" / "drop";
  const nlohmann::json metrics = run_explicit_scenario(sc, {out, nullptr});

  ASSERT_TRUE(fs::is_directory(out));
  for (const char* name : {"metrics.json", "scenario.toml", "final.csv"})
    EXPECT_TRUE(fs::is_regular_file(out / name)) << name;
  EXPECT_FALSE(fs::exists(out / "particles.pvd"));
  EXPECT_EQ(entries_containing(out.parent_path(), "incomplete"), 0);
  EXPECT_EQ(entries_containing(out.parent_path(), "previous"), 0);

  const nlohmann::json written = nlohmann::json::parse(read_text(out / "metrics.json"));
  EXPECT_EQ(written, metrics);
  for (const char* key : {"particles", "steps", "time_step_s", "wall_time_s", "kinetic_energy_j",
                          "rotational_energy_j", "scenario"})
    EXPECT_TRUE(written.contains(key)) << key;
  EXPECT_EQ(written["particles"], 2);
  EXPECT_EQ(written["steps"], 10);  // 1e-5 s at 1e-6 s
  EXPECT_DOUBLE_EQ(written["time_step_s"].get<double>(), 1e-6);
  EXPECT_GE(written["wall_time_s"].get<double>(), 0.0);
  ASSERT_TRUE(written["scenario"].is_object());
  EXPECT_DOUBLE_EQ(written["scenario"]["material"]["density_kg_m3"].get<double>(), 4430.0);
  EXPECT_DOUBLE_EQ(written["scenario"]["simulation"]["duration_s"].get<double>(), 1e-5);

  // Free flight: no contacts, so v = v0 + g t exactly enough, and the energy follows.
  const double t = 1e-5, g = 9.81;
  const double mass = 4430.0 * std::numbers::pi / 6.0 * std::pow(kDiameter, 3);
  const double expected_ke = 0.5 * mass * (2.0 * (g * t) * (g * t) + 1.0);
  EXPECT_NEAR(written["kinetic_energy_j"].get<double>(), expected_ke, 1e-9 * expected_ke);
  EXPECT_NEAR(written["rotational_energy_j"].get<double>(), 0.0, 1e-30);

  const auto final_state = io::read_particle_table(out / "final.csv");
  ASSERT_EQ(final_state.size(), 2u);
  EXPECT_EQ(final_state[0].id, 1);
  EXPECT_EQ(final_state[1].id, 2);
  EXPECT_NEAR(final_state[0].velocity.z, -g * t, 1e-9 * g * t);
  EXPECT_NEAR(final_state[0].position.z, 5e-4 - 0.5 * g * t * t, 1e-12 * 5e-4);
  EXPECT_NEAR(final_state[1].position.x, 8e-4 + 1.0 * t, 1e-12 * 8e-4);
  EXPECT_DOUBLE_EQ(final_state[1].velocity.x, 1.0);
  EXPECT_DOUBLE_EQ(final_state[0].diameter, kDiameter);

  // scenario.toml is the resolved scenario, readable as a scenario.
  EXPECT_EQ(read(out / "scenario.toml").resolved(), sc.resolved());
}

TEST_F(Scenario, RunWritesFramesWhenAsked) {
  const ExplicitScenario sc =
      read(write_scenario(basic("time_step_s = 1e-6\n") +
                          "[output]\nframes_every_s = 5e-6\nfinal_state_csv = \"end.csv\"\n"));
  const fs::path out = dir_ / "framed";
  const nlohmann::json metrics = run_explicit_scenario(sc, {out, nullptr});
  EXPECT_TRUE(fs::is_regular_file(out / "end.csv"));
  EXPECT_FALSE(fs::exists(out / "final.csv"));
  ASSERT_TRUE(fs::is_regular_file(out / "particles.pvd"));
  ASSERT_TRUE(fs::is_directory(out / "frames"));
  std::vector<std::string> vtp;
  for (const auto& entry : fs::directory_iterator(out / "frames"))
    if (entry.path().filename().string().starts_with("particles_"))
      vtp.push_back(entry.path().filename().string());
  // Frames at t = 0, 5 and 10 us.
  EXPECT_EQ(vtp.size(), 3u);
  EXPECT_EQ(metrics["frames"], 3);
  const std::string pvd = read_text(out / "particles.pvd");
  for (const auto& name : vtp) EXPECT_TRUE(mentions(pvd, name)) << name << " not in\n" << pvd;
  for (const auto& name : vtp) EXPECT_TRUE(mentions(read_text(out / "frames" / name), "VTKFile"));
}

TEST_F(Scenario, FailedRunLeavesNoFolder) {
  ExplicitScenario sc = read(write_scenario(basic()));
  // An impossible step that only the Simulation sees (the reader was given a sane one).
  sc.simulation.time_step = 1.0;
  const fs::path out = dir_ / "runs" / "failed";
  fs::create_directories(out.parent_path());
  EXPECT_THROW(run_explicit_scenario(sc, {out, nullptr}), Error);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(entries_containing(out.parent_path(), "incomplete"), 0);

  sc = read(write_scenario(basic()));
  sc.particles.clear();
  EXPECT_THROW(run_explicit_scenario(sc, {out, nullptr}), Error);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(entries_containing(out.parent_path(), "incomplete"), 0);
}

TEST_F(Scenario, FailedRunKeepsTheOlderRun) {
  const ExplicitScenario good = read(write_scenario(basic("time_step_s = 1e-6\n")));
  const fs::path out = dir_ / "run";
  run_explicit_scenario(good, {out, nullptr});
  const std::string before = read_text(out / "metrics.json");
  ExplicitScenario bad = good;
  bad.simulation.time_step = 1.0;
  EXPECT_THROW(run_explicit_scenario(bad, {out, nullptr}), Error);
  EXPECT_EQ(read_text(out / "metrics.json"), before);
  EXPECT_EQ(entries_containing(dir_, "incomplete"), 0);
}

TEST_F(Scenario, RerunReplacesTheFolder) {
  ExplicitScenario sc = read(write_scenario(basic("time_step_s = 1e-6\n")));
  const fs::path out = dir_ / "run";
  run_explicit_scenario(sc, {out, nullptr});
  { std::ofstream(out / "stale.txt") << "old"; }
  sc.duration_s = 3e-6;
  const nlohmann::json metrics = run_explicit_scenario(sc, {out, nullptr});
  EXPECT_EQ(metrics["steps"], 3);
  EXPECT_EQ(nlohmann::json::parse(read_text(out / "metrics.json"))["steps"], 3);
  EXPECT_FALSE(fs::exists(out / "stale.txt"));
  EXPECT_EQ(entries_containing(dir_, "previous"), 0);
  EXPECT_EQ(entries_containing(dir_, "incomplete"), 0);
}

// ---- The command-line program ----

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

// Runs the spreadsim binary with `arguments`; returns its exit status (-1 if it did not exit).
int spreadsim(const std::string& arguments, const fs::path& stdout_file,
              const fs::path& stderr_file) {
  const std::string command = quoted(SPREADSIM_BINARY) + " " + arguments + " >" +
                              quoted(stdout_file) + " 2>" + quoted(stderr_file);
  const int status = std::system(command.c_str());
  return (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
}

TEST_F(Scenario, CliRunWritesTheRunFolderAndHonoursSet) {
  // The file asks for a long run; the override shortens it to a few steps.
  const fs::path file = write_scenario(std::string(kDomain) +
                                       "[simulation]\nduration_s = 1.0\n"
                                       "[particles]\nfile = \"particles.csv\"\n");
  const fs::path out = dir_ / "cli-run";
  const int rc = spreadsim("run " + quoted(file) + " --out " + quoted(out) +
                               " --quiet --set simulation.duration_s=1e-5 --threads 1",
                           dir_ / "stdout.txt", dir_ / "stderr.txt");
  ASSERT_EQ(rc, 0) << read_text(dir_ / "stderr.txt");
  ASSERT_TRUE(fs::is_regular_file(out / "metrics.json"));
  const auto metrics = nlohmann::json::parse(read_text(out / "metrics.json"));
  const double dt = metrics["time_step_s"].get<double>();
  EXPECT_NEAR(dt, stable_step_for(kDiameter), 1e-9 * dt);
  EXPECT_EQ(metrics["steps"].get<long>(), static_cast<long>(std::ceil(1e-5 / dt - 1e-9)));
  EXPECT_DOUBLE_EQ(metrics["scenario"]["simulation"]["duration_s"].get<double>(), 1e-5);
  EXPECT_EQ(metrics["threads"], 1);
  EXPECT_TRUE(fs::is_regular_file(out / "final.csv"));
  EXPECT_TRUE(mentions(read_text(dir_ / "stdout.txt"), out.string()));
  EXPECT_EQ(read_text(dir_ / "stderr.txt"), "");  // --quiet
}

TEST_F(Scenario, CliBadSetKeyFailsNamingTheKey) {
  const fs::path file = write_scenario(basic());
  const fs::path out = dir_ / "cli-bad";
  const int rc = spreadsim(
      "run " + quoted(file) + " --out " + quoted(out) + " --quiet --set material.restitutoin=0.5",
      dir_ / "stdout.txt", dir_ / "stderr.txt");
  EXPECT_NE(rc, 0);
  const std::string err = read_text(dir_ / "stderr.txt");
  EXPECT_TRUE(mentions(err, "material.restitutoin")) << err;
  EXPECT_FALSE(fs::exists(out));

  // A value out of range given with --set is refused the same way.
  const int rc2 = spreadsim(
      "run " + quoted(file) + " --out " + quoted(out) + " --quiet --set material.restitution=1.5",
      dir_ / "stdout.txt", dir_ / "stderr.txt");
  EXPECT_NE(rc2, 0);
  EXPECT_TRUE(mentions(read_text(dir_ / "stderr.txt"), "material.restitution"));
  EXPECT_FALSE(fs::exists(out));

  // A malformed assignment names --set.
  const int rc3 =
      spreadsim("run " + quoted(file) + " --out " + quoted(out) + " --quiet --set nonsense",
                dir_ / "stdout.txt", dir_ / "stderr.txt");
  EXPECT_NE(rc3, 0);
  EXPECT_TRUE(mentions(read_text(dir_ / "stderr.txt"), "--set")) << read_text(dir_ / "stderr.txt");
}

TEST_F(Scenario, CliRefusesToReplaceAFolderUnlessToldTo) {
  const fs::path file = write_scenario(basic("time_step_s = 1e-6\n"));
  const fs::path out = dir_ / "mine";
  fs::create_directories(out);
  std::ofstream(out / "notes.txt") << "the user's own file\n";
  const std::string command = "run " + quoted(file) + " --out " + quoted(out) + " --quiet";
  EXPECT_NE(spreadsim(command, dir_ / "stdout.txt", dir_ / "stderr.txt"), 0);
  EXPECT_TRUE(mentions(read_text(dir_ / "stderr.txt"), "--overwrite"))
      << read_text(dir_ / "stderr.txt");
  EXPECT_EQ(read_text(out / "notes.txt"), "the user's own file\n");
  EXPECT_FALSE(fs::exists(out / "metrics.json"));
  ASSERT_EQ(spreadsim(command + " --overwrite", dir_ / "stdout.txt", dir_ / "stderr.txt"), 0)
      << read_text(dir_ / "stderr.txt");
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
}

TEST_F(Scenario, CliNeverDropsAnUnfinishedSpreadingRun) {
  const std::string mini = quoted(fs::path(SPREADSIM_TEST_DATA_DIR) / "spreading_mini.toml");
  const fs::path out = dir_ / "spread";
  const std::string small =
      " --set powder.particles=300 --set geometry.reservoir_length_mm=0.7 --quiet --out " +
      quoted(out);
  ASSERT_EQ(spreadsim("run " + mini + small + " --pause-at-s 0.002", dir_ / "stdout.txt",
                      dir_ / "stderr.txt"),
            0)
      << read_text(dir_ / "stderr.txt");
  const std::string checkpoint = read_text(fs::path(out.string() + ".partial") / "checkpoint.bin");
  ASSERT_FALSE(checkpoint.empty());
  EXPECT_NE(
      spreadsim("run " + mini + small + " --overwrite", dir_ / "stdout.txt", dir_ / "stderr.txt"),
      0);
  EXPECT_TRUE(mentions(read_text(dir_ / "stderr.txt"), "--restart"))
      << read_text(dir_ / "stderr.txt");
  EXPECT_EQ(read_text(fs::path(out.string() + ".partial") / "checkpoint.bin"), checkpoint);
}

TEST_F(Scenario, CliMissingScenarioFails) {
  const int rc =
      spreadsim("run " + quoted(dir_ / "absent.toml") + " --quiet --out " + quoted(dir_ / "x"),
                dir_ / "stdout.txt", dir_ / "stderr.txt");
  EXPECT_NE(rc, 0);
  EXPECT_TRUE(mentions(read_text(dir_ / "stderr.txt"), "absent.toml"));
}

TEST_F(Scenario, CliHelpExitsZero) {
  EXPECT_EQ(spreadsim("run --help", dir_ / "run-help.txt", dir_ / "stderr.txt"), 0);
  EXPECT_TRUE(mentions(read_text(dir_ / "run-help.txt"), "--set"));
  EXPECT_EQ(spreadsim("bench --help", dir_ / "bench-help.txt", dir_ / "stderr.txt"), 0);
  EXPECT_TRUE(mentions(read_text(dir_ / "bench-help.txt"), "--steps"));
  EXPECT_NE(spreadsim("", dir_ / "stdout.txt", dir_ / "stderr.txt"),
            0);  // a sub-command is required
}

}  // namespace
}  // namespace spreadsim::process
