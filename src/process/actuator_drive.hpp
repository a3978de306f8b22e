#pragma once
// The roller's transverse oscillation driven by the testbed's voice coil ([kinematics.actuator]):
// the design's oscillator with the chosen spring set, the feedforward drive for the target sine,
// and the driven axis the tool carries (dem/driven_axis.hpp).
#include "actuator/feedforward_drive.hpp"
#include "dem/driven_axis.hpp"
#include "process/spreading_scenario.hpp"

namespace spreadsim::process {

struct ActuatorDrive {
  actuator::FeedforwardDrive drive;
  double sample_period_s = 0.0;
  // The load on the simulated width scaled to the roller's length.
  double load_scale = 1.0;
};

// For a resolved scenario with an actuator: the oscillation is driven from `start_s` to `end_s`
// (the spread's end: the roller then rings down on its springs).
ActuatorDrive actuator_drive(const SpreadingScenario& resolved, double start_s, double end_s);
dem::DrivenAxis driven_axis(const ActuatorDrive& drive);

}  // namespace spreadsim::process
