#include "actuator/feedforward_drive.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace spreadsim::actuator {

double FeedforwardDrive::commanded_amplitude_m() const {
  return std::min(target.amplitude_m,
                  reachable_amplitude_m(oscillator, target.frequency_hz, force_limit_n));
}

double FeedforwardDrive::force_amplitude_n() const {
  return actuator::force_amplitude_n(oscillator, target.frequency_hz, commanded_amplitude_m());
}

double FeedforwardDrive::target_m(double time_s) const {
  return time_s < start_s ? 0.0 : target.position_m(time_s - start_s);
}

double FeedforwardDrive::force_n(double time_s) const {
  if (time_s < start_s || time_s >= end_s) return 0.0;
  const double w = 2.0 * std::numbers::pi * target.frequency_hz;
  const double phase = w * (time_s - start_s) + target.phase_rad;
  const Oscillator& o = oscillator;
  return commanded_amplitude_m() * ((o.stiffness_n_m - o.moving_mass_kg * w * w) * std::sin(phase) +
                                    o.damping_n_s_m * w * std::cos(phase));
}

double free_amplitude_m(const FeedforwardDrive& drive, double sample_period_s) {
  const double x = std::numbers::pi * drive.target.frequency_hz * sample_period_s;
  return drive.commanded_amplitude_m() * (x > 0.0 ? std::sin(x) / x : 1.0);
}

}  // namespace spreadsim::actuator
