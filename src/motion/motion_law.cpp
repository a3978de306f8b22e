#include "motion/motion_law.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace spreadsim::motion {
namespace {
constexpr double two_pi = 2.0 * std::numbers::pi;
}

Vec3 Traverse::displacement(double t) const {
  return (std::clamp(t, start_s, end_s) - start_s) * velocity;
}

Vec3 Traverse::velocity_at(double t) const {
  return (t >= start_s && t < end_s) ? velocity : Vec3{};
}

Vec3 LinearOscillation::displacement(double t) const {
  return (amplitude_m * std::sin(two_pi * frequency_hz * t)) * direction;
}

Vec3 LinearOscillation::velocity_at(double t) const {
  return (amplitude_m * two_pi * frequency_hz * std::cos(two_pi * frequency_hz * t)) * direction;
}

double AngularOscillation::angle(double t) const {
  return amplitude_rad * std::sin(two_pi * frequency_hz * t);
}

double AngularOscillation::rate(double t) const {
  return amplitude_rad * two_pi * frequency_hz * std::cos(two_pi * frequency_hz * t);
}

BodyState BodyMotion::at(double t) const {
  BodyState s{origin, {}, 0.0, 0.0};
  for (const auto& law : translations)
    std::visit([&](const auto& l) {
      s.position += l.displacement(t);
      s.velocity += l.velocity_at(t);
    }, law);
  for (const auto& law : rotations)
    std::visit([&](const auto& l) {
      s.angle += l.angle(t);
      s.angular_velocity += l.rate(t);
    }, law);
  return s;
}

Vec3 rotate(const Vec3& v, const Vec3& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return c * v + s * cross(axis, v) + ((1.0 - c) * dot(axis, v)) * axis;
}

}  // namespace spreadsim::motion
