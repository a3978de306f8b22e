#pragma once
// The roles a contact law is composed of (DESIGN.md section 3). Each role is a stateless function
// of explicit inputs and, where it has one, its own history; the order of evaluation lives in the
// signatures: the normal force is an argument of the friction and rolling roles.
#include <algorithm>
#include <cmath>
#include <concepts>
#include <numbers>

#include "core/kernel.hpp"
#include "core/vec3.hpp"
#include "dem/kernels/contact_parameters.hpp"

namespace spreadsim::dem {

// The roles are written without branches (a choice is a select of two computed values), so that
// a loop over contacts vectorises: every lane computes both sides and keeps one.

// Rotates a history spring into the tangent plane with normal n, keeping its length, so that a
// spring accumulated in an older contact frame does not grow or shrink when the frame turns.
// A spring along n (or none) has no in-plane part and becomes zero.
SPREADSIM_KERNEL Vec3 project_keeping_length(const Vec3& spring, const Vec3& n) {
  const double length_squared = norm_squared(spring);
  const Vec3 in_plane = spring - dot(spring, n) * n;
  const double in_plane_squared = norm_squared(in_plane);
  const bool has_plane_part = in_plane_squared > 0.0;
  const double scale = std::sqrt(length_squared / (has_plane_part ? in_plane_squared : 1.0));
  return in_plane * (has_plane_part ? scale : 0.0);
}

// f scaled down to length `limit` where it is longer; the spring that gives the capped force.
struct CappedForce {
  Vec3 force;
  bool slipping;
};
SPREADSIM_KERNEL CappedForce cap_length(const Vec3& f, double limit) {
  const double f_squared = norm_squared(f);
  const bool slipping = f_squared > limit * limit;
  const double scale = limit / std::sqrt(slipping ? f_squared : 1.0);
  return {f * (slipping ? scale : 1.0), slipping};
}
SPREADSIM_KERNEL Vec3 select(bool condition, const Vec3& a, const Vec3& b) {
  return {condition ? a.x : b.x, condition ? a.y : b.y, condition ? a.z : b.z};
}

// ---- Normal: linear spring-dashpot, F_n = k_n delta + d_n v_n (v_n: approach speed). ----------
template <bool TensionCutoff>
struct LinearSpringDashpot {
  static constexpr bool tension_cutoff = TensionCutoff;
  // Positive pushes the bodies apart. With the cut-off the contact force is never attractive;
  // attraction then comes only from the adhesion role.
  SPREADSIM_KERNEL static double force(double overlap, double approach_speed, double damping,
                                       const ContactParameters& p) {
    const double f = p.normal_stiffness * overlap + damping * approach_speed;
    return TensionCutoff ? std::max(f, 0.0) : f;
  }
};

// ---- Tangential: linear spring with history and Coulomb stick/slip. ----------------------------
// The spring xi is rotated into the tangent plane and advanced by dt v_t; the trial force
// -k_t xi - d_t v_t is capped at mu F_n, and on slip the spring is reset to the length that
// reproduces the capped force (Luding 2008, Granular Matter 10:235, eqs. 13-16).
struct CoulombTangential {
  SPREADSIM_KERNEL static Vec3 force(const Vec3& n, const Vec3& tangential_velocity,
                                     double normal_force, double damping, Vec3& spring,
                                     const ContactParameters& p, double dt) {
    const Vec3 stretched = project_keeping_length(spring, n) + dt * tangential_velocity;
    const Vec3 trial = -p.tangential_stiffness * stretched - damping * tangential_velocity;
    const auto [f, slipping] = cap_length(trial, p.friction * std::max(normal_force, 0.0));
    spring = select(slipping, (-1.0 / p.tangential_stiffness) * (f + damping * tangential_velocity),
                    stretched);
    return f;
  }
};

// ---- Rolling resistance. The rolling velocity is v_r = R* n x (w_i - w_j); each role returns a
// "rolling force" F_r, whose moment on body i is R* F_r x n (and the opposite on body j). --------
struct CoulombRolling {  // elastic-plastic spring, moment limit mu_r F_n R*
  static constexpr bool has_history = true;
  SPREADSIM_KERNEL static Vec3 force(const Vec3& n, const Vec3& rolling_velocity,
                                     double normal_force, Vec3& spring, const ContactParameters& p,
                                     double dt) {
    const Vec3 stretched = project_keeping_length(spring, n) + dt * rolling_velocity;
    const auto [f, slipping] = cap_length(-p.rolling_stiffness * stretched,
                                          p.rolling_friction * std::max(normal_force, 0.0));
    spring = select(slipping, (-1.0 / p.rolling_stiffness) * f, stretched);
    return f;
  }
};

// Viscous variant without history: |F_r| = mu_r F_n |v_r| / sqrt(|v_r|^2 + v_ref^2), linear in
// v_r below the reference speed and the Coulomb value above it, so it never reverses a roll.
struct ViscousRolling {
  static constexpr bool has_history = false;
  SPREADSIM_KERNEL static Vec3 force(const Vec3&, const Vec3& rolling_velocity, double normal_force,
                                     Vec3&, const ContactParameters& p, double) {
    const double limit = p.rolling_friction * std::max(normal_force, 0.0);
    const double v_ref = p.rolling_reference_speed;
    return (-limit / std::sqrt(norm_squared(rolling_velocity) + v_ref * v_ref)) * rolling_velocity;
  }
};

struct NoRolling {
  static constexpr bool has_history = false;
  SPREADSIM_KERNEL static Vec3 force(const Vec3&, const Vec3&, double, Vec3&,
                                     const ContactParameters&, double) {
    return {};
  }
};

// ---- Adhesion: van der Waals with DMT saturation. Returns the attractive magnitude. -----------
// F = 4 pi gamma R* for g <= g0 (overlap included), A R* / (6 g^2) for g0 < g <= g_cut, else 0;
// g0 = sqrt(A / (24 pi gamma)) makes the two branches meet (Meier et al. 2019, Powder Technol.).
struct DmtAdhesion {
  static constexpr bool enabled = true;
  SPREADSIM_KERNEL static double force(double gap, double effective_radius,
                                       const ContactParameters& p) {
    // No surface energy, no adhesion: a factor rather than a branch (the same for every contact
    // of a kind, so the compiler hoists it; a branch would stop AVX2 vectorisation).
    const double on = p.surface_energy > 0.0 ? 1.0 : 0.0;
    const bool acts = gap <= p.adhesion_cutoff(effective_radius);
    const bool saturated = gap <= p.saturation_gap;
    const double free_gap = saturated ? 1.0 : gap;  // keeps the unused branch finite
    const double van_der_waals = p.hamaker * effective_radius / (6.0 * free_gap * free_gap);
    const double f =
        saturated ? 4.0 * std::numbers::pi * p.surface_energy * effective_radius : van_der_waals;
    return (acts ? f : 0.0) * on;
  }
};

struct NoAdhesion {
  static constexpr bool enabled = false;
  SPREADSIM_KERNEL static double force(double, double, const ContactParameters&) { return 0.0; }
};

// ---- Concepts naming what each role must offer. -----------------------------------------------
template <typename T>
concept NormalRole = requires(double x, const ContactParameters& p) {
  { T::force(x, x, x, p) } -> std::same_as<double>;
  { T::tension_cutoff } -> std::convertible_to<bool>;
};
template <typename T>
concept TangentialRole = requires(const Vec3& v, Vec3& s, double x, const ContactParameters& p) {
  { T::force(v, v, x, x, s, p, x) } -> std::same_as<Vec3>;
};
template <typename T>
concept RollingRole = requires(const Vec3& v, Vec3& s, double x, const ContactParameters& p) {
  { T::force(v, v, x, s, p, x) } -> std::same_as<Vec3>;
  { T::has_history } -> std::convertible_to<bool>;
};
template <typename T>
concept AdhesionRole = requires(double x, const ContactParameters& p) {
  { T::force(x, x, p) } -> std::same_as<double>;
  { T::enabled } -> std::convertible_to<bool>;
};

}  // namespace spreadsim::dem
