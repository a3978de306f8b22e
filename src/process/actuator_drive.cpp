#include "process/actuator_drive.hpp"

#include "actuator/spring_sets.hpp"
#include "core/error.hpp"

namespace spreadsim::process {

ActuatorDrive actuator_drive(const SpreadingScenario& sc, double start_s, double end_s) {
  const ActuatorDriveSpec& a = *sc.kinematics.actuator;
  const actuator::ActuatorDesign design = actuator::read_actuator_design(a.spring_sets_file);
  const actuator::SpringSet* set = actuator::find_spring_set(design, a.spring_set);
  if (!set) throw Error(a.spring_sets_file.string() + ": no spring set '" + a.spring_set + "'");
  const actuator::VoiceCoilLimits& motor = design.motor;
  const MotionTerm& k = sc.kinematics;
  ActuatorDrive d;
  d.drive = {actuator::oscillator_of(design, *set),
             {k.frequency_hz, k.amplitude_m, k.phase_rad, 0.0},
             start_s,
             end_s,
             a.continuous_force_limit ? motor.continuous_force_n : motor.intermittent_force_n};
  d.sample_period_s = 1.0 / a.controller_rate_hz;
  d.load_scale = a.roller_length_m / sc.bed.width_m;
  return d;
}

dem::DrivenAxis driven_axis(const ActuatorDrive& d) {
  const actuator::Oscillator& o = d.drive.oscillator;
  return {{0.0, 1.0, 0.0},   o.moving_mass_kg,
          o.stiffness_n_m,   o.damping_n_s_m,
          d.load_scale,      d.drive.start_s,
          d.sample_period_s, [drive = d.drive](double t) { return drive.force_n(t); }};
}

}  // namespace spreadsim::process
