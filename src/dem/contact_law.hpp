#pragma once
// A contact law composed at compile time from its roles, and the few compositions a run can
// choose from (a std::variant visited once per force loop, never per contact).
#include <cmath>
#include <variant>

#include "dem/contact_roles.hpp"

namespace spreadsim::dem {

// Per-contact state, kept beside its pair and carried across neighbour-list rebuilds.
struct ContactHistory {
  Vec3 tangential_spring;
  Vec3 rolling_spring;
};

// What a law needs to know about one contact. Body j may be a wall (R_j infinite, w_j = 0).
struct ContactGeometry {
  Vec3 normal;              // unit vector from the centre of i towards body j
  double gap;               // surface separation; negative is overlap
  double effective_radius;  // R*
  double root_effective_mass;  // sqrt(m*), m* the effective mass
  double lever_i;           // distance from the centre of i to the contact point
  double lever_j;           // the same for j (unused for walls)
};

// R* = R_i R_j / (R_i + R_j) and sqrt(m*), m* = m_i m_j / (m_i + m_j): a pair's constants.
inline double effective_radius(double radius_i, double radius_j) { return radius_i * radius_j / (radius_i + radius_j); }
inline double root_effective_mass(double mass_i, double mass_j) { return std::sqrt(mass_i * mass_j / (mass_i + mass_j)); }

struct ContactMotion {
  Vec3 velocity_i, velocity_j;  // centre velocities (j: the wall's surface velocity)
  Vec3 angular_velocity_i, angular_velocity_j;
};

struct ContactResult {
  Vec3 force_i;  // force on i; j receives the opposite
  Vec3 torque_i;
  Vec3 torque_j;
};

template <NormalRole Normal, TangentialRole Tangential, RollingRole Rolling, AdhesionRole Adhesion>
struct ContactLaw {
  using normal_role = Normal;
  using rolling_role = Rolling;
  static constexpr bool has_adhesion = Adhesion::enabled;

  // Furthest gap at which the law still acts.
  static double reach(double effective_radius, const ContactParameters& p) {
    return has_adhesion ? p.adhesion_cutoff(effective_radius) : 0.0;
  }

  // Full evaluation for a pair within reach. Contact forces and history only when overlapping:
  // both are computed either way and the overlap selects them, without a branch (see the roles).
  SPREADSIM_LAW_INLINE static ContactResult evaluate(const ContactGeometry& g, const ContactMotion& m,
                                ContactHistory& history, const ContactParameters& p, double dt) {
    const Vec3& n = g.normal;
    const bool overlapping = g.gap < 0.0;
    const double overlap = -g.gap;
    const Vec3 contact_velocity = m.velocity_i - m.velocity_j +
                                  cross(m.angular_velocity_i, g.lever_i * n) +
                                  cross(m.angular_velocity_j, g.lever_j * n);
    const double approach_speed = dot(contact_velocity, n);
    const double damping = p.damping_factor * g.root_effective_mass;
    const double spring_force = Normal::force(overlap, approach_speed, damping, p);
    const double normal_force = overlapping ? spring_force : 0.0;
    const Vec3 tangential_velocity = contact_velocity - approach_speed * n;
    ContactHistory next = history;
    const Vec3 friction = Tangential::force(n, tangential_velocity, normal_force, damping,
                                            next.tangential_spring, p, dt);
    const Vec3 rolling_velocity =
        g.effective_radius * cross(n, m.angular_velocity_i - m.angular_velocity_j);
    const Vec3 rolling = Rolling::force(n, rolling_velocity, normal_force, next.rolling_spring, p, dt);
    const Vec3 rolling_torque = g.effective_radius * cross(rolling, n);
    const Vec3 n_cross_friction = cross(n, friction);
    ContactResult r{select(overlapping, friction - normal_force * n, Vec3{}),
                    select(overlapping, g.lever_i * n_cross_friction + rolling_torque, Vec3{}),
                    select(overlapping, g.lever_j * n_cross_friction - rolling_torque, Vec3{})};
    history.tangential_spring = select(overlapping, next.tangential_spring, history.tangential_spring);
    history.rolling_spring = select(overlapping, next.rolling_spring, history.rolling_spring);
    if constexpr (has_adhesion) r.force_i += Adhesion::force(g.gap, g.effective_radius, p) * n;
    return r;
  }
};

template <bool TensionCutoff, typename Rolling, typename Adhesion>
using SpringDashpotLaw =
    ContactLaw<LinearSpringDashpot<TensionCutoff>, CoulombTangential, Rolling, Adhesion>;

// Every composition a run can choose. Adding a role variant means adding its entries here.
using AnyContactLaw = std::variant<
    SpringDashpotLaw<true, CoulombRolling, DmtAdhesion>,
    SpringDashpotLaw<true, ViscousRolling, DmtAdhesion>,
    SpringDashpotLaw<true, NoRolling, DmtAdhesion>,
    SpringDashpotLaw<false, CoulombRolling, DmtAdhesion>,
    SpringDashpotLaw<false, ViscousRolling, DmtAdhesion>,
    SpringDashpotLaw<false, NoRolling, DmtAdhesion>,
    SpringDashpotLaw<true, CoulombRolling, NoAdhesion>,
    SpringDashpotLaw<true, ViscousRolling, NoAdhesion>,
    SpringDashpotLaw<true, NoRolling, NoAdhesion>,
    SpringDashpotLaw<false, CoulombRolling, NoAdhesion>,
    SpringDashpotLaw<false, ViscousRolling, NoAdhesion>,
    SpringDashpotLaw<false, NoRolling, NoAdhesion>>;

// Picks the composition for a material, once per run.
AnyContactLaw choose_contact_law(const Material& material);

}  // namespace spreadsim::dem
