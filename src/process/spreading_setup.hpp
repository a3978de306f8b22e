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

// The stages follow each other: fill (at t = 0), settle, lift, spread, relax; then analyse.
struct StageTimes {
  double settle_end_s = 0.0;
  double lift_end_s = 0.0;
  double spread_end_s = 0.0;
  double relax_end_s = 0.0;
  double kinematics_start_s = 0.0;  // the lift's end, or when the tool reaches start_x_mm
};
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
  analysis::LayerAnalysisSettings analysis;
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
