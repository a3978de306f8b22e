#include "actuator/oscillator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace spreadsim::actuator {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Force amplitude per metre of amplitude (the dynamic stiffness |k_T - m omega^2 + i b omega|).
double dynamic_stiffness_n_m(const Oscillator& o, double angular_frequency_rad_s) {
  const double w = angular_frequency_rad_s;
  return std::hypot(o.stiffness_n_m - o.moving_mass_kg * w * w, o.damping_n_s_m * w);
}

}  // namespace

double natural_frequency_hz(const Oscillator& o) {
  return std::sqrt(o.stiffness_n_m / o.moving_mass_kg) / kTwoPi;
}

double force_amplitude_n(const Oscillator& o, double frequency_hz, double amplitude_m) {
  return amplitude_m * dynamic_stiffness_n_m(o, kTwoPi * frequency_hz);
}

double minimum_force_frequency_hz(const Oscillator& o) {
  const double m = o.moving_mass_kg, b = o.damping_n_s_m;
  // d/d(omega^2) of (k - m omega^2)^2 + b^2 omega^2 vanishes at omega^2 = k/m - b^2/(2 m^2).
  const double omega_squared = o.stiffness_n_m / m - b * b / (2.0 * m * m);
  return std::sqrt(std::max(omega_squared, 0.0)) / kTwoPi;
}

double reachable_amplitude_m(const Oscillator& o, double frequency_hz, double force_limit_n) {
  const double reach = force_limit_n / dynamic_stiffness_n_m(o, kTwoPi * frequency_hz);
  return std::min(reach, o.amplitude_limit_m);
}

std::optional<FrequencyBand> force_band(const Oscillator& o, double amplitude_m,
                                        double force_limit_n) {
  if (amplitude_m > o.amplitude_limit_m) return std::nullopt;
  // |F| <= F_max  <=>  m^2 s^2 + (b^2 - 2 k m) s + k^2 - (F_max/A)^2 <= 0 with s = omega^2:
  // the band lies between the roots of a quadratic in s.
  const double m = o.moving_mass_kg, k = o.stiffness_n_m, b = o.damping_n_s_m;
  const double r = force_limit_n / amplitude_m;
  const double discriminant = b * b * b * b - 4.0 * k * m * b * b + 4.0 * m * m * r * r;
  if (discriminant < 0.0) return std::nullopt;
  const double centre = 2.0 * k * m - b * b;
  const double upper = (centre + std::sqrt(discriminant)) / (2.0 * m * m);
  if (upper < 0.0) return std::nullopt;
  const double lower = (centre - std::sqrt(discriminant)) / (2.0 * m * m);
  return FrequencyBand{std::sqrt(std::max(lower, 0.0)) / kTwoPi, std::sqrt(upper) / kTwoPi};
}

}  // namespace spreadsim::actuator
