#pragma once
// Motion laws of rigid bodies as typed pure functions of time, and their composition. A body
// translates (sum of its translation laws) and turns about one fixed axis through its reference
// point (sum of its rotation laws).
//
// Sign convention: angles and angular velocities are right-handed about the body's axis (+y for
// a roller). A roller traversing in +x rolls forward (like a wheel) with a positive angular
// velocity about +y; counter-rotation, the study's kinematic, turns the other way, so that the
// roller's lower surface moves in +x, with the traverse, against the powder ahead of it.
#include <cmath>
#include <limits>
#include <variant>
#include <vector>

#include "core/vec3.hpp"

namespace spreadsim::motion {

// The time interval in which a law acts. Before it the law contributes nothing; after it the law
// holds the displacement or angle it reached, with zero velocity (a tool stops where it is).
struct ActiveWindow {
  double start_s = 0.0;
  double end_s = std::numeric_limits<double>::infinity();
  bool contains(double t) const { return t >= start_s && t < end_s; }
  // Time since the start, clamped to the window: the law's own clock.
  double elapsed(double t) const;
};

// x(t) = velocity * (t - start) inside the window (the tool's traverse).
struct Traverse {
  Vec3 velocity;
  double start_s = 0.0;
  double end_s = std::numeric_limits<double>::infinity();
  Vec3 displacement(double t) const;
  Vec3 velocity_at(double t) const;
};

// Moves by `distance` between start and end with the velocity profile sin(pi tau), zero at
// both ends, so that a piston lifting a loose pile does not throw it (the piston lift).
struct SmoothTraverse {
  Vec3 distance;
  double start_s = 0.0;
  double end_s = 1.0;
  Vec3 displacement(double t) const;
  Vec3 velocity_at(double t) const;
};

// x(t) = direction * amplitude * sin(2 pi f (t - start) + phase): transverse (y) or vertical (z)
// oscillation. A phase other than 0 or pi starts the body at amplitude * sin(phase), a step at
// the window's start (how a vibration locked to another oscillation at a phase begins).
struct LinearOscillation {
  Vec3 direction;
  double amplitude_m = 0.0;
  double frequency_hz = 0.0;
  ActiveWindow window;
  double phase_rad = 0.0;
  Vec3 displacement(double t) const;
  Vec3 velocity_at(double t) const;
};

// theta(t) = omega (t - start) (constant rotation; negative omega about +y is counter-rotation).
struct Rotation {
  double angular_velocity_rad_s = 0.0;
  ActiveWindow window;
  double angle(double t) const { return angular_velocity_rad_s * window.elapsed(t); }
  double rate(double t) const { return window.contains(t) ? angular_velocity_rad_s : 0.0; }
};

// theta(t) = theta0 sin(2 pi f (t - start) + phase).
struct AngularOscillation {
  double amplitude_rad = 0.0;
  double frequency_hz = 0.0;
  ActiveWindow window;
  double phase_rad = 0.0;
  double angle(double t) const;
  double rate(double t) const;
};

using TranslationLaw = std::variant<Traverse, SmoothTraverse, LinearOscillation>;
using RotationLaw = std::variant<Rotation, AngularOscillation>;

// Where a body is at time t: reference point, its velocity, angle and rate about the axis.
struct BodyState {
  Vec3 position;
  Vec3 velocity;
  double angle = 0.0;
  double angular_velocity = 0.0;
};

struct BodyMotion {
  Vec3 origin;               // reference point at t = 0 (e.g. the roller's axis)
  Vec3 axis{0.0, 1.0, 0.0};  // unit rotation axis through the reference point
  std::vector<TranslationLaw> translations;
  std::vector<RotationLaw> rotations;
  // Where the body stands beyond its laws, and how fast it moves there: a degree of freedom the
  // simulation integrates (dem/driven_axis.hpp), zero for a body that its laws alone move. at(t)
  // adds the present value at any t: it is a state, not a law of time.
  Vec3 driven_offset;
  Vec3 driven_velocity;

  BodyState at(double t) const;
  bool moves() const { return !translations.empty() || !rotations.empty(); }
};

// Rotation of `v` by `angle` about the unit `axis` (Rodrigues' formula).
Vec3 rotate(const Vec3& v, const Vec3& axis, double angle);

// The same rotation with its cosine and sine computed once, for applying it to many vectors.
struct Rotor {
  Vec3 axis;
  double c = 1.0, s = 0.0;
  Rotor(const Vec3& unit_axis, double angle)
      : axis(unit_axis), c(std::cos(angle)), s(std::sin(angle)) {}
  Vec3 operator()(const Vec3& v) const {
    return c * v + s * cross(axis, v) + ((1.0 - c) * dot(axis, v)) * axis;
  }
  Rotor inverse() const {
    Rotor r = *this;
    r.s = -s;
    return r;
  }
};

}  // namespace spreadsim::motion
