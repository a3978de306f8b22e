#pragma once
// A spreading scenario: powder, bed and reservoir, tool and kinematic, stages, analysis, output
// (DESIGN.md sections 2 to 5). Lengths are read in the units their keys name and held in SI.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <toml++/toml.h>

#include "core/config.hpp"
#include "dem/material.hpp"
#include "geometry/rough_roller.hpp"
#include "powder/size_distribution.hpp"
#include "process/body_materials.hpp"

namespace spreadsim::process {

enum class Kinematic {
  none,
  counter_rotation,
  angular_oscillation,
  transverse_oscillation,
  vertical_oscillation
};
std::string to_string(Kinematic kinematic);

struct PowderSpec {
  long particles = 42000;
  double d10_m = 23.4e-6, d50_m = 31.5e-6, d90_m = 43.4e-6, cutoff_m = 88e-6;
  powder::PercentileBasis basis = powder::PercentileBasis::number;
  std::uint64_t seed = 1;
};

// x spreads, y is periodic, z is up; the substrate is z = 0 over x in [0, bed_length], the
// reservoir x in [-reservoir_length, 0] below it.
struct BedSpec {
  double width_m = 1e-3;
  double bed_length_m = 12e-3;
  double gap_m = 100e-6;  // tool's lowest point above the substrate
  double reservoir_length_m = 2e-3;
  std::optional<double> piston_end_height_m;  // piston top after the lift; default: the gap
  // The raised edge of a build plate: its first edge_length_m stand edge_height_m above the rest.
  double edge_height_m = 0.0, edge_length_m = 0.0;
  double substrate_friction = 0.8;
  double substrate_surface_energy_factor = 1.0;
  std::string substrate_material;  // a name in [materials] (then the two above are unused)
};

enum class ToolShape { roller, cylinder, blade, stl };
std::string to_string(ToolShape shape);

struct ToolSpec {
  ToolShape shape = ToolShape::roller;
  double diameter_m = 10e-3;  // roller and cylinder
  int segments = 125;         // roller
  // Roller: its centre lies runout_m from the axis it turns about, runout_phase_rad from straight
  // below it (0: the gap is the smallest clearance over a turn, at the start).
  double runout_m = 0.0, runout_phase_rad = 0.0;
  // Roller: a rough surface (geometry/rough_roller.hpp) when roughness.ra_m > 0.
  geometry::Roughness roughness;
  double blade_thickness_m = 1e-3, blade_height_m = 5e-3;
  std::filesystem::path stl_file;
  double stl_unit_m = 1e-3;  // STL coordinates are millimetres unless told
  double friction = 0.8;
  double surface_energy_factor = 1.0;
  std::string material;  // a name in [materials] (then the two above are unused)
};

// What a term moves: the tool, or the build plate (the bed: substrate, reservoir walls and frame).
enum class MovedBody { tool, plate };

// One term of the tool's motion beside its traverse, or of the plate's.
struct MotionTerm {
  Kinematic type = Kinematic::none;
  MovedBody body = MovedBody::tool;
  double frequency_hz = 0.0;   // oscillations
  double amplitude_m = 0.0;    // transverse and vertical oscillation
  double amplitude_rad = 0.0;  // angular oscillation
  double rpm = 0.0;            // counter-rotation
  double phase_rad = 0.0;      // oscillations: sin(2 pi f t + phase)
};

// The tool's transverse oscillation driven by the testbed's voice coil instead of prescribed
// ([kinematics.actuator]): the roller's displacement along y follows the actuator model
// (actuator/spring_sets.hpp) under a feedforward controller and the powder's load.
struct ActuatorDriveSpec {
  std::filesystem::path spring_sets_file;  // the design; default: the shipped spring sets
  std::string spring_set;                  // default: the set needing least force at the frequency
  bool continuous_force_limit = false;     // the voice coil's continuous limit, else intermittent
  double controller_rate_hz = 8000.0;
  // The real roller's length: the load on the simulated width, scaled to it, acts on the roller.
  double roller_length_m = 80e-3;
};

// The tool's kinematic (`type` and its keys, a vertical oscillation excepted) and any further
// terms summed with it ([[kinematics.terms]]: e.g. a vertical vibration locked to a transverse
// oscillation).
struct KinematicSpec : MotionTerm {
  std::vector<MotionTerm> terms;
  // Every term starts when the tool's reference point reaches this x (the experiment starts the
  // oscillation at the plate's edge); by default with the traverse.
  std::optional<double> start_x_m;
  std::optional<ActuatorDriveSpec> actuator;  // drives the transverse oscillation
};
// The sum of the vertical oscillations' amplitudes that move `body`.
double vertical_amplitude(const KinematicSpec& kinematics, MovedBody body);

// Stage durations and tool travel; absent values are derived when the set-up is built.
struct StageSpec {
  double traverse_velocity_m_s = 25e-3;
  std::optional<double> settle_s, lift_s;
  double relax_s = 5e-3;
  std::optional<double> tool_start_x_m, tool_stop_x_m;  // the tool's reference point
  // Multi-layer spreading: after each layer's relax the plate lowers by layer_thickness_m, the
  // tool returns to its start above the powder at return_velocity_m_s (peak), and the piston
  // lifts the next dose by dose_m; the first lift stops (layers - 1) doses short of the gap.
  int layers = 1;
  std::optional<double> layer_thickness_m;  // default: the gap
  std::optional<double> dose_m;  // default: twice the layer's volume over the reservoir's area
  double return_velocity_m_s = 0.2;
};

struct AnalysisSpec {
  double window_start_m = 3e-3;
  double window_length_m = 5e-3;
  double bin_m = 100e-6;
  double voxel_m = 2.5e-6;
  double pixel_m = 10e-6;
  // Particles whose centre is higher than this above the substrate are not part of the layer:
  // in flight, or hanging on the tool. Default: twice the gap.
  std::optional<double> layer_top_m;
};

struct NumericsSpec {
  Vec3 gravity{0.0, 0.0, -9.81};
  std::optional<double> time_step_s;  // default: 0.75 * 0.22 * sqrt(m_min / k_n)
  bool allow_unstable_time_step = false;
  std::optional<double> neighbour_skin_m;  // default: a quarter of the largest diameter
  int resort_every_builds = 20;
  double max_particle_speed_m_s = 5.0;  // the runaway guard
};

struct SpreadOutputSpec {
  std::optional<double> frames_every_s;
  std::optional<double> thermo_every_s;  // thermo.csv rows; default about 500 over the run
  double checkpoint_every_min = 10.0;
  std::string final_state_csv = "final.csv";
};

struct SpreadingScenario {
  std::string name;
  std::filesystem::path source;
  dem::Material material;  // the powder's
  BodyMaterials body_materials;
  PowderSpec powder;
  BedSpec bed;
  ToolSpec tool;
  KinematicSpec kinematics;
  StageSpec stages;
  AnalysisSpec analysis;
  NumericsSpec numerics;
  SpreadOutputSpec output;
};

// A document with a [spreading] table is a spreading scenario.
bool is_spreading_scenario(ConfigDocument& document);
// Reads and validates; every problem is a ConfigError naming file, line and key.
SpreadingScenario read_spreading_scenario(ConfigDocument& document);

// The scenario as TOML in the units of its keys, optional values only where present; reading
// it again gives the same scenario (and, with the derived values filled in, the same run).
toml::table scenario_table(const SpreadingScenario& scenario);

}  // namespace spreadsim::process
