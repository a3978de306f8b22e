#pragma once
// Turns a spreading scenario into the engine's world: the powder on its fill grid, the bed with
// its reservoir and piston, the tool and its kinematic, and the stage schedule. Every body moves
// by motion laws fixed here as functions of time, so a run is reproducible from the scenario
// alone and a checkpoint needs only the engine state.
#include <optional>
#include <string>
#include <vector>

#include "analysis/layer_quality.hpp"
#include "dem/simulation.hpp"
#include "process/actuator_drive.hpp"
#include "process/spreading_scenario.hpp"

namespace spreadsim::process {

// A layer's stages from its lift on: the first layer's lift starts when the settle ends, a later
// layer's when its return ends (the plate lowered, the tool back at its start above the powder).
struct LayerStages {
  double lift_start_s = 0.0;
  double lift_end_s = 0.0;
  double spread_end_s = 0.0;
  double relax_end_s = 0.0;
  double kinematics_start_s = 0.0;  // the lift's end, or when the tool reaches start_x_mm
};

// The stages follow each other: fill (at t = 0), settle, then the first layer's lift, spread and
// relax (this struct's own fields); for each later layer return, lift, spread and relax again;
// then analyse.
struct StageTimes : LayerStages {
  std::vector<LayerStages> later_layers;
  double settle_end_s() const { return lift_start_s; }
  double end_s() const {
    return later_layers.empty() ? relax_end_s : later_layers.back().relax_end_s;
  }
};
// Every layer's stages, the first one's included.
std::vector<LayerStages> every_layer(const StageTimes& stages);
// "settle", "lift", "spread", "relax" (the first layer), "return 2", "lift 2", ... , "analyse".
std::string stage_at(const StageTimes& stages, double t);
// The stage end times of a resolved scenario (every stage duration and tool position set).
StageTimes stage_times(const SpreadingScenario& resolved);

struct SpreadingSetup {
  SpreadingScenario resolved;  // the scenario with every derived default filled in
  dem::SimulationSettings simulation;
  dem::ParticleStore particles;
  std::vector<dem::MeshWall> bodies;  // "bed" (substrate and reservoir walls), "piston", "tool"
  StageTimes stages;
  double reservoir_depth_m = 0.0;  // piston top below the substrate before the lift
  double largest_diameter_m = 0.0;
  double powder_solid_volume_m3 = 0.0;
  analysis::LayerAnalysisSettings analysis;  // of the last layer: the plate at its lowest
  // Where the plate's top lies during each layer's spread (0 for the first, then lower by the
  // layer thickness each time).
  std::vector<double> plate_levels_m;
  std::optional<ActuatorDrive> actuator;  // with [kinematics.actuator]: what drives the tool
};

// When the tool's reference point passes over the analysis window, within the oscillation's
// time: the part of the spread that lays the analysed layer, over which its motion is judged.
struct TimeWindow {
  double from_s = 0.0, to_s = 0.0;
};
TimeWindow analysis_window_pass(const SpreadingScenario& resolved, const StageTimes& stages);

// The scenario with every derived default filled in (time step, stage durations, tool start
// and stop), without building the world: what a run folder's scenario.toml records.
SpreadingScenario resolve_spreading_scenario(const SpreadingScenario& scenario);

// Throws spreadsim::Error naming the scenario keys when the set-up cannot be built (a reservoir
// narrower than the largest particle, a time step above the stable one).
SpreadingSetup build_spreading_setup(const SpreadingScenario& scenario);

}  // namespace spreadsim::process
