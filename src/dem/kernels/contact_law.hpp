#pragma once
// A contact law composed at compile time from its roles, and what it reads and returns for one
// contact: plain values and stateless functions, the same on every backend.
#include "core/kernel.hpp"
#include "dem/kernels/contact_roles.hpp"
#include "dem/kernels/contact_state.hpp"
#include "dem/kernels/pair_geometry.hpp"

namespace spreadsim::dem {

// Per-contact state, kept beside its pair and carried across neighbour-list rebuilds.
struct ContactHistory {
  Vec3 tangential_spring;
  Vec3 rolling_spring;
};

struct ContactResult {
  Vec3 force_i;  // force on i; j receives the opposite
  Vec3 torque_i;
  Vec3 torque_j;
};

template <NormalRole Normal, DampingRole Damping, TangentialRole Tangential, RollingRole Rolling,
          AdhesionRole Adhesion>
struct ContactLaw {
  using normal_role = Normal;
  static constexpr bool has_adhesion = Adhesion::enabled;
  // Whether each contact brings its own surface energy (ContactGeometry::surface_energy_factor).
  static constexpr bool scattered_adhesion = Adhesion::scattered;

  // Furthest gap at which the law still acts.
  SPREADSIM_KERNEL static double reach(double effective_radius, const ContactParameters& p) {
    return has_adhesion ? p.adhesion_cutoff(effective_radius) : 0.0;
  }

  // Full evaluation for a pair within reach. Contact forces and history only when overlapping:
  // both are computed either way and the overlap selects them, without a branch (see the roles).
  SPREADSIM_KERNEL static ContactResult evaluate(const ContactGeometry& g, const ContactMotion& m,
                                                 ContactHistory& history,
                                                 const ContactParameters& p, double dt) {
    const ContactState s = contact_state(g, m, dt);
    const Vec3& n = s.normal;
    const bool overlapping = s.gap < 0.0;
    const DampingCoefficients damping = Damping::coefficients(s, p);
    const double spring_force = Normal::force(s, damping.normal, p);
    const double normal_force = overlapping ? spring_force : 0.0;
    ContactHistory next = history;
    const Vec3 friction =
        Tangential::force(s, normal_force, damping.tangential, next.tangential_spring, p);
    const Vec3 rolling =
        Rolling::force(s, normal_force, Tangential::stiffness(s, p), next.rolling_spring, p);
    const Vec3 rolling_torque = s.effective_radius * cross(rolling, n);
    const Vec3 n_cross_friction = cross(n, friction);
    ContactResult r{select(overlapping, friction - normal_force * n, Vec3{}),
                    select(overlapping, g.lever_i * n_cross_friction + rolling_torque, Vec3{}),
                    select(overlapping, g.lever_j * n_cross_friction - rolling_torque, Vec3{})};
    history.tangential_spring =
        select(overlapping, next.tangential_spring, history.tangential_spring);
    history.rolling_spring = select(overlapping, next.rolling_spring, history.rolling_spring);
    if constexpr (has_adhesion) r.force_i += Adhesion::force(s, p) * n;
    return r;
  }
};

// The two normal laws, each with its damping, and any tangential, rolling and adhesion role.
template <typename Tangential, typename Rolling, typename Adhesion>
using LinearLaw =
    ContactLaw<LinearSpringDashpot, LinearRestitutionDamping, Tangential, Rolling, Adhesion>;
template <typename Tangential, typename Rolling, typename Adhesion>
using HertzLaw =
    ContactLaw<HertzSpringDashpot, HertzRestitutionDamping, Tangential, Rolling, Adhesion>;

// The reference study's linear spring-dashpot law, and Hertz-Mindlin.
template <typename Rolling, typename Adhesion>
using SpringDashpotLaw = LinearLaw<LinearTangential, Rolling, Adhesion>;
template <typename Rolling, typename Adhesion>
using HertzMindlinLaw = HertzLaw<MindlinTangential, Rolling, Adhesion>;

}  // namespace spreadsim::dem
