#include "motion/motion_law.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace spreadsim::motion {
namespace {
constexpr double two_pi = 2.0 * std::numbers::pi;

// The oscillation's argument 2 pi f (t - start) + phase, the time clamped to the window.
double oscillation_argument(double frequency_hz, double phase_rad, const ActiveWindow& window,
                            double t) {
  return two_pi * frequency_hz * window.elapsed(t) + phase_rad;
}

}  // namespace

Vec3 Traverse::displacement(double t) const {
  return (std::clamp(t, start_s, end_s) - start_s) * velocity;
}

Vec3 Traverse::velocity_at(double t) const {
  return (t >= start_s && t < end_s) ? velocity : Vec3{};
}

double ActiveWindow::elapsed(double t) const {
  return std::clamp(t, start_s, end_s) - start_s;
}

Vec3 SmoothTraverse::displacement(double t) const {
  const double tau = std::clamp((t - start_s) / (end_s - start_s), 0.0, 1.0);
  return (0.5 * (1.0 - std::cos(std::numbers::pi * tau))) * distance;
}

Vec3 SmoothTraverse::velocity_at(double t) const {
  if (t < start_s || t >= end_s) return {};
  const double duration = end_s - start_s;
  return (0.5 * std::numbers::pi / duration *
          std::sin(std::numbers::pi * (t - start_s) / duration)) *
         distance;
}

// Nothing before the window, the sine inside it, held after it.
Vec3 LinearOscillation::displacement(double t) const {
  if (t < window.start_s) return {};
  return (amplitude_m * std::sin(oscillation_argument(frequency_hz, phase_rad, window, t))) *
         direction;
}

Vec3 LinearOscillation::velocity_at(double t) const {
  if (!window.contains(t)) return {};
  return (amplitude_m * two_pi * frequency_hz *
          std::cos(oscillation_argument(frequency_hz, phase_rad, window, t))) *
         direction;
}

double AngularOscillation::angle(double t) const {
  if (t < window.start_s) return 0.0;
  return amplitude_rad * std::sin(oscillation_argument(frequency_hz, phase_rad, window, t));
}

double AngularOscillation::rate(double t) const {
  if (!window.contains(t)) return 0.0;
  return amplitude_rad * two_pi * frequency_hz *
         std::cos(oscillation_argument(frequency_hz, phase_rad, window, t));
}

BodyState BodyMotion::at(double t) const {
  BodyState s{origin + driven_offset, driven_velocity, 0.0, 0.0};
  for (const auto& law : translations)
    std::visit(
        [&](const auto& l) {
          s.position += l.displacement(t);
          s.velocity += l.velocity_at(t);
        },
        law);
  for (const auto& law : rotations)
    std::visit(
        [&](const auto& l) {
          s.angle += l.angle(t);
          s.angular_velocity += l.rate(t);
        },
        law);
  return s;
}

Vec3 rotate(const Vec3& v, const Vec3& axis, double angle) {
  return Rotor(axis, angle)(v);
}

}  // namespace spreadsim::motion
