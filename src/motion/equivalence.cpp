#include "motion/equivalence.hpp"

#include <numbers>
#include <string>

#include "core/error.hpp"
#include "core/format.hpp"

namespace spreadsim::motion {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kSecondsPerMinute = 60.0;

double require_positive(double value, const char* what) {
  if (!(value > 0.0))
    throw Error(std::string(what) + " must be positive, got " + format_number(value));
  return value;
}

}  // namespace

double rotation_surface_speed(double angular_velocity_rad_s, double radius_m) {
  return angular_velocity_rad_s * radius_m;
}

double angular_oscillation_surface_speed(double frequency_hz, double angular_amplitude_rad,
                                         double radius_m) {
  return kTwoPi * frequency_hz * angular_amplitude_rad * radius_m;
}

double transverse_surface_speed(double frequency_hz, double amplitude_m) {
  return kTwoPi * frequency_hz * amplitude_m;
}

double arc_length_amplitude(double angular_amplitude_rad, double radius_m) {
  return angular_amplitude_rad * radius_m;
}

double rpm_to_surface_speed(double rpm, double radius_m) {
  return rotation_surface_speed(rpm * kTwoPi / kSecondsPerMinute, radius_m);
}

double surface_speed_to_rpm(double surface_speed_m_s, double radius_m) {
  return surface_speed_m_s / require_positive(radius_m, "roller radius") * kSecondsPerMinute /
         kTwoPi;
}

double transverse_frequency_for_surface_speed(double surface_speed_m_s, double amplitude_m) {
  return surface_speed_m_s / (kTwoPi * require_positive(amplitude_m, "transverse amplitude"));
}

double angular_oscillation_frequency_for_surface_speed(double surface_speed_m_s,
                                                       double angular_amplitude_rad,
                                                       double radius_m) {
  return transverse_frequency_for_surface_speed(
      surface_speed_m_s,
      arc_length_amplitude(require_positive(angular_amplitude_rad, "angular amplitude"),
                           require_positive(radius_m, "roller radius")));
}

}  // namespace spreadsim::motion
