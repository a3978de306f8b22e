#pragma once
// A scenario whose particles are listed in a file: domain, material, walls, duration, output.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "core/config.hpp"
#include "dem/simulation.hpp"
#include "io/particle_table.hpp"
#include "process/body_materials.hpp"

namespace spreadsim::process {

struct OutputSettings {
  std::string final_state_csv = "final.csv";
  std::optional<double> frames_every_s;
  std::optional<double> thermo_every_s;  // thermo.csv rows; default about 500 over the run
};

struct ExplicitScenario {
  std::string name;
  dem::SimulationSettings simulation;
  double duration_s = 0.0;
  std::filesystem::path particles_file;
  std::vector<io::ParticleRecord> particles;
  std::vector<dem::PlaneWall> walls;
  std::vector<std::string> wall_materials;  // beside walls: a name in [materials], or empty
  BodyMaterials body_materials;
  OutputSettings output;

  dem::ParticleStore particle_store() const;
  // The scenario with every default filled in; reading it again gives the same scenario.
  toml::table resolved() const;
};

// Reads and validates a scenario; every problem is a ConfigError naming file, line and key.
ExplicitScenario read_explicit_scenario(ConfigDocument& document);

}  // namespace spreadsim::process
