#include "process/actuator_drive.hpp"

#include <algorithm>

#include "actuator/spring_sets.hpp"

namespace spreadsim::process {

ActuatorDrive actuator_drive(const SpreadingScenario& sc, double start_s, double end_s) {
  const ActuatorDriveSpec& a = *sc.kinematics.actuator;
  const actuator::ActuatorDesign design = actuator::read_actuator_design(a.spring_sets_file);
  const auto set = std::find_if(design.sets.begin(), design.sets.end(),
                                [&](const auto& s) { return s.name == a.spring_set; });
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

TimeWindow analysis_window_pass(const SpreadingScenario& sc, const StageTimes& st) {
  const auto at_x = [&](double x) {
    return st.lift_end_s + (x - *sc.stages.tool_start_x_m) / sc.stages.traverse_velocity_m_s;
  };
  return {
      std::max(at_x(sc.analysis.window_start_m), st.kinematics_start_s),
      std::min(at_x(sc.analysis.window_start_m + sc.analysis.window_length_m), st.spread_end_s)};
}

}  // namespace spreadsim::process
