#pragma once
// A contact law composed at compile time from its roles, and what it reads and returns for one
// contact: plain values and stateless functions, the same on every backend.
#include "core/kernel.hpp"
#include "dem/kernels/contact_roles.hpp"
#include "dem/kernels/pair_geometry.hpp"

namespace spreadsim::dem {

// Per-contact state, kept beside its pair and carried across neighbour-list rebuilds.
struct ContactHistory {
  Vec3 tangential_spring;
  Vec3 rolling_spring;
};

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
  SPREADSIM_KERNEL static double reach(double effective_radius, const ContactParameters& p) {
    return has_adhesion ? p.adhesion_cutoff(effective_radius) : 0.0;
  }

  // Full evaluation for a pair within reach. Contact forces and history only when overlapping:
  // both are computed either way and the overlap selects them, without a branch (see the roles).
  SPREADSIM_KERNEL static ContactResult evaluate(const ContactGeometry& g, const ContactMotion& m,
                                                 ContactHistory& history,
                                                 const ContactParameters& p, double dt) {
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
    const Vec3 rolling =
        Rolling::force(n, rolling_velocity, normal_force, next.rolling_spring, p, dt);
    const Vec3 rolling_torque = g.effective_radius * cross(rolling, n);
    const Vec3 n_cross_friction = cross(n, friction);
    ContactResult r{select(overlapping, friction - normal_force * n, Vec3{}),
                    select(overlapping, g.lever_i * n_cross_friction + rolling_torque, Vec3{}),
                    select(overlapping, g.lever_j * n_cross_friction - rolling_torque, Vec3{})};
    history.tangential_spring =
        select(overlapping, next.tangential_spring, history.tangential_spring);
    history.rolling_spring = select(overlapping, next.rolling_spring, history.rolling_spring);
    if constexpr (has_adhesion) r.force_i += Adhesion::force(g.gap, g.effective_radius, p) * n;
    return r;
  }
};

// The linear spring-dashpot law with Coulomb friction, its rolling and adhesion roles chosen.
template <bool TensionCutoff, typename Rolling, typename Adhesion>
using SpringDashpotLaw =
    ContactLaw<LinearSpringDashpot<TensionCutoff>, CoulombTangential, Rolling, Adhesion>;

}  // namespace spreadsim::dem
