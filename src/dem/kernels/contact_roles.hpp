#pragma once
// The roles a contact law is composed of (DESIGN.md section 3). Each role is a stateless function
// of the contact's state and, where it has one, its own history; the order of evaluation lives in
// the signatures: the damping is an argument of the normal and friction roles, the normal force
// of the friction and rolling roles.
#include <algorithm>
#include <cmath>
#include <concepts>
#include <numbers>

#include "core/kernel.hpp"
#include "core/vec3.hpp"
#include "dem/kernels/contact_parameters.hpp"
#include "dem/kernels/contact_state.hpp"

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

// ---- Damping: the dashpot coefficients d_n and d_t, each role matched to a normal law so that a
// head-on impact rebounds with the material's restitution. ---------------------------------------
struct DampingCoefficients {
  double normal, tangential;
};

// Linear spring-dashpot: d_n = d_t = factor sqrt(m*) (material.cpp: restitution_damping_factor).
struct LinearRestitutionDamping {
  SPREADSIM_KERNEL static DampingCoefficients coefficients(const ContactState& s,
                                                           const ContactParameters& p) {
    const double d = p.damping_factor * s.root_effective_mass;
    return {d, d};
  }
};

// Hertz: d_n = factor sqrt(m*) sqrt(a), proportional to sqrt(m* S_n) with the contact stiffness
// S_n = 2 E* a (Tsuji et al. 1992, Powder Technol. 71:239), which makes the restitution the same
// at every impact speed; the factor is solved for the material's restitution
// (material.cpp: hertz_damping_coefficient). d_t follows sqrt(S_t / S_n) of Mindlin's stiffness.
struct HertzRestitutionDamping {
  SPREADSIM_KERNEL static DampingCoefficients coefficients(const ContactState& s,
                                                           const ContactParameters& p) {
    const double d = p.damping_factor * s.root_effective_mass * std::sqrt(s.contact_radius());
    return {d, p.tangential_damping_ratio * d};
  }
};

// ---- Normal: elastic force plus dashpot, F_n = F_e + d_n v_n. Positive pushes the bodies apart.
// With the tension cut-off the contact force is never attractive; attraction then comes only from
// the adhesion role. `energy` is the elastic energy stored at an overlap. ------------------------
SPREADSIM_KERNEL double cut_off_tension(double f, const ContactParameters& p) {
  return p.tension_cutoff ? std::max(f, 0.0) : f;
}

struct LinearSpringDashpot {  // F_e = k_n delta
  SPREADSIM_KERNEL static double force(const ContactState& s, double damping,
                                       const ContactParameters& p) {
    return cut_off_tension(p.normal_stiffness * s.overlap + damping * s.approach_speed, p);
  }
  static double energy(double overlap, double, const ContactParameters& p) {
    return 0.5 * p.normal_stiffness * overlap * overlap;
  }
};

struct HertzSpringDashpot {  // F_e = 4/3 E* sqrt(R*) delta^(3/2) = 4/3 E* a delta
  SPREADSIM_KERNEL static double force(const ContactState& s, double damping,
                                       const ContactParameters& p) {
    return cut_off_tension(
        p.hertz_modulus * s.contact_radius() * s.overlap + damping * s.approach_speed, p);
  }
  static double energy(double overlap, double effective_radius, const ContactParameters& p) {
    return 0.4 * p.hertz_modulus * std::sqrt(effective_radius * overlap) * overlap * overlap;
  }
};

// ---- Tangential: a spring xi with history and Coulomb stick/slip. The spring is rotated into the
// tangent plane and advanced by dt v_t; `stiffness` is the role's k_t, which the Coulomb rolling
// spring shares. ----------------------------------------------------------------------------------
SPREADSIM_KERNEL Vec3 stretched_spring(const ContactState& s, const Vec3& spring,
                                       const Vec3& tangential_velocity) {
  return project_keeping_length(spring, s.normal) + s.dt * tangential_velocity;
}

// Linear: k_t = kappa k_n. The trial force -k_t xi - d_t v_t is capped at mu F_n, and on slip the
// spring is reset to the length that reproduces the capped force (Luding 2008, Granular Matter
// 10:235, eqs. 13-16).
struct LinearTangential {
  SPREADSIM_KERNEL static double stiffness(const ContactState&, const ContactParameters& p) {
    return p.tangential_stiffness;
  }
  SPREADSIM_KERNEL static Vec3 force(const ContactState& s, double normal_force, double damping,
                                     Vec3& spring, const ContactParameters& p) {
    const Vec3 tangential_velocity = s.tangential_velocity();
    const Vec3 stretched = stretched_spring(s, spring, tangential_velocity);
    const double k = stiffness(s, p);
    const Vec3 trial = -k * stretched - damping * tangential_velocity;
    const auto [f, slipping] = cap_length(trial, p.friction * std::max(normal_force, 0.0));
    spring = select(slipping, (-1.0 / k) * (f + damping * tangential_velocity), stretched);
    return f;
  }
};

// Mindlin: k_t = 8 G* a (Mindlin 1949, the no-slip stiffness), which changes with the overlap. The
// spring's own force -k_t xi is capped at mu F_n and the spring shortened to it, and the dashpot is
// added after, the total capped again (LIGGGHTS' tangential history, similarly, adds the dashpot
// only while the spring sticks): a spring reset to include the dashpot, as the linear role does,
// would point against the sliding when the dashpot alone exceeds mu F_n, and the changing k_t
// would then turn a gross slide into a false stick.
// Apart, k_t is zero and the reset is never selected (nor kept: contact_law.hpp).
struct MindlinTangential {
  SPREADSIM_KERNEL static double stiffness(const ContactState& s, const ContactParameters& p) {
    return p.mindlin_modulus * s.contact_radius();
  }
  SPREADSIM_KERNEL static Vec3 force(const ContactState& s, double normal_force, double damping,
                                     Vec3& spring, const ContactParameters& p) {
    const Vec3 tangential_velocity = s.tangential_velocity();
    const Vec3 stretched = stretched_spring(s, spring, tangential_velocity);
    const double k = stiffness(s, p);
    const double limit = p.friction * std::max(normal_force, 0.0);
    const auto [elastic, slipping] = cap_length(-k * stretched, limit);
    spring = select(slipping, (-1.0 / k) * elastic, stretched);
    return cap_length(elastic - damping * tangential_velocity, limit).force;
  }
};

// ---- Rolling resistance. The rolling velocity is v_r = R* n x (w_i - w_j); each role returns a
// "rolling force" F_r, whose moment on body i is R* F_r x n (and the opposite on body j). The
// spring of the Coulomb role has the tangential role's stiffness. --------------------------------
struct CoulombRolling {  // elastic-plastic spring, moment limit mu_r F_n R*
  static constexpr bool has_history = true;
  SPREADSIM_KERNEL static Vec3 force(const ContactState& s, double normal_force, double stiffness,
                                     Vec3& spring, const ContactParameters& p) {
    const Vec3 stretched = project_keeping_length(spring, s.normal) + s.dt * s.rolling_velocity();
    const auto [f, slipping] =
        cap_length(-stiffness * stretched, p.rolling_friction * std::max(normal_force, 0.0));
    spring = select(slipping, (-1.0 / stiffness) * f, stretched);
    return f;
  }
};

// Viscous variant without history: |F_r| = mu_r F_n |v_r| / sqrt(|v_r|^2 + v_ref^2), linear in
// v_r below the reference speed and the Coulomb value above it, so it never reverses a roll.
struct ViscousRolling {
  static constexpr bool has_history = false;
  SPREADSIM_KERNEL static Vec3 force(const ContactState& s, double normal_force, double, Vec3&,
                                     const ContactParameters& p) {
    const double limit = p.rolling_friction * std::max(normal_force, 0.0);
    const double v_ref = p.rolling_reference_speed;
    const Vec3 rolling_velocity = s.rolling_velocity();
    return (-limit / std::sqrt(norm_squared(rolling_velocity) + v_ref * v_ref)) * rolling_velocity;
  }
};

struct NoRolling {
  static constexpr bool has_history = false;
  SPREADSIM_KERNEL static Vec3 force(const ContactState&, double, double, Vec3&,
                                     const ContactParameters&) {
    return {};
  }
};

// ---- Adhesion: van der Waals with DMT saturation. Returns the attractive magnitude. -----------
// F = 4 pi gamma R* for g <= g0 (overlap included), A R* / (6 g^2) for g0 < g <= g_cut, else 0;
// g0 = sqrt(A / (24 pi gamma)) makes the two branches meet (Meier et al. 2019, Powder Technol.).
struct DmtAdhesion {
  static constexpr bool enabled = true;
  static constexpr bool scattered = false;
  SPREADSIM_KERNEL static double force(const ContactState& s, const ContactParameters& p) {
    return force(s.gap, s.effective_radius, p);
  }
  SPREADSIM_KERNEL static double force(double gap, double effective_radius,
                                       const ContactParameters& p) {
    return force(gap, effective_radius, 1.0, p);
  }
  // With the contact's own surface energy f gamma: the saturated force scales with f, the
  // saturation gap is g0 / sqrt(f) (gap sqrt(f) <= g0), the tail does not depend on gamma. With
  // f = 1 the factor folds away.
  SPREADSIM_KERNEL static double force(double gap, double effective_radius, double f,
                                       const ContactParameters& p) {
    // No surface energy, no adhesion: a factor rather than a branch (the same for every contact
    // of a kind, so the compiler hoists it; a branch would stop AVX2 vectorisation).
    const double on = p.surface_energy > 0.0 ? 1.0 : 0.0;
    const bool acts = gap <= p.adhesion_cutoff(effective_radius);
    const bool saturated = gap * std::sqrt(f) <= p.saturation_gap;
    const double free_gap = saturated ? 1.0 : gap;  // keeps the unused branch finite
    const double van_der_waals = p.hamaker * effective_radius / (6.0 * free_gap * free_gap);
    const double force = saturated
                             ? 4.0 * std::numbers::pi * p.surface_energy * f * effective_radius
                             : van_der_waals;
    return (acts ? force : 0.0) * on;
  }
};

// DMT adhesion with each contact's surface energy (ContactState::surface_energy_factor, from
// dem/surface_energy_scatter.hpp).
struct ScatteredDmtAdhesion {
  static constexpr bool enabled = true;
  static constexpr bool scattered = true;
  SPREADSIM_KERNEL static double force(const ContactState& s, const ContactParameters& p) {
    return DmtAdhesion::force(s.gap, s.effective_radius, s.surface_energy_factor, p);
  }
};

struct NoAdhesion {
  static constexpr bool enabled = false;
  static constexpr bool scattered = false;
  SPREADSIM_KERNEL static double force(const ContactState&, const ContactParameters&) {
    return 0.0;
  }
};

// ---- Concepts naming what each role must offer. -----------------------------------------------
template <typename T>
concept DampingRole = requires(const ContactState& s, const ContactParameters& p) {
  { T::coefficients(s, p) } -> std::same_as<DampingCoefficients>;
};
template <typename T>
concept NormalRole = requires(const ContactState& s, double x, const ContactParameters& p) {
  { T::force(s, x, p) } -> std::same_as<double>;
  { T::energy(x, x, p) } -> std::same_as<double>;
};
template <typename T>
concept TangentialRole = requires(const ContactState& s, Vec3& v, double x,
                                  const ContactParameters& p) {
  { T::stiffness(s, p) } -> std::same_as<double>;
  { T::force(s, x, x, v, p) } -> std::same_as<Vec3>;
};
template <typename T>
concept RollingRole = requires(const ContactState& s, Vec3& v, double x,
                               const ContactParameters& p) {
  { T::force(s, x, x, v, p) } -> std::same_as<Vec3>;
  { T::has_history } -> std::convertible_to<bool>;
};
template <typename T>
concept AdhesionRole = requires(const ContactState& s, const ContactParameters& p) {
  { T::force(s, p) } -> std::same_as<double>;
  { T::enabled } -> std::convertible_to<bool>;
  { T::scattered } -> std::convertible_to<bool>;
};

}  // namespace spreadsim::dem
