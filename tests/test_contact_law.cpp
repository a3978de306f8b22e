// Each role of the contact law against its formula (DESIGN.md section 3).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/contact_law.hpp"

namespace spreadsim::dem {
namespace {

constexpr double pi = std::numbers::pi;

ContactParameters study_parameters() { return derive_contact_parameters(Material{}); }

TEST(ContactParameters, StiffnessRatioAndDampingFollowTheirFormulas) {
  const Material m;
  const ContactParameters p = derive_contact_parameters(m);
  const double kappa = (1 - 0.342) / (1 - 0.171);
  EXPECT_DOUBLE_EQ(p.tangential_stiffness, kappa * 0.34);
  EXPECT_DOUBLE_EQ(p.rolling_stiffness, kappa * 0.34);
  const double ln_e = std::log(0.4);
  const double mass = 1e-10;
  EXPECT_NEAR(p.damping_factor * std::sqrt(mass),
              2 * std::abs(ln_e) * std::sqrt(0.34 * mass / (ln_e * ln_e + pi * pi)), 1e-20);
  EXPECT_DOUBLE_EQ(restitution_damping_factor(1.0, 0.34), 0.0);
  EXPECT_DOUBLE_EQ(restitution_damping_factor(0.0, 0.34), 2 * std::sqrt(0.34));  // critical
  // Saturation gap of the study's adhesion: sqrt(A / (24 pi gamma)) ~ 2.9 nm.
  EXPECT_NEAR(p.saturation_gap, 2.88e-9, 0.01e-9);
}

TEST(ContactParameters, WallScalesSurfaceEnergyAndKeepsBranchesContinuous) {
  const ContactParameters p = with_wall(study_parameters(), 0.3, 0.1);
  EXPECT_DOUBLE_EQ(p.friction, 0.3);
  EXPECT_DOUBLE_EQ(p.surface_energy, 0.064e-3);
  const double r = 15e-6;
  const double saturated = DmtAdhesion::force(0.0, r, p);
  EXPECT_NEAR(DmtAdhesion::force(p.saturation_gap * (1 + 1e-9), r, p), saturated, 1e-6 * saturated);
}

TEST(DefaultTimeStep, IsTheCriticalStepWithMargin) {
  EXPECT_DOUBLE_EQ(default_time_step(2e-12, 0.5), 0.75 * 0.22 * std::sqrt(4e-12));
}

TEST(NormalRole, SpringPlusDashpotAndTensionCutoff) {
  const ContactParameters p = study_parameters();
  EXPECT_DOUBLE_EQ(LinearSpringDashpot<true>::force(1e-7, 0.01, 1e-6, p), 0.34e-7 + 1e-8);
  // Separating fast: the dashpot would pull; with the cut-off the contact force is zero.
  EXPECT_DOUBLE_EQ(LinearSpringDashpot<true>::force(1e-7, -1.0, 1e-6, p), 0.0);
  EXPECT_DOUBLE_EQ(LinearSpringDashpot<false>::force(1e-7, -1.0, 1e-6, p), 0.34e-7 - 1e-6);
}

TEST(TangentialRole, SticksElasticallyBelowTheCoulombLimit) {
  ContactParameters p = study_parameters();
  Vec3 spring{};
  const Vec3 n{0, 0, 1}, v{1e-4, 0, 0};
  const double dt = 1e-7, damping = 1e-7, normal_force = 1e-6;
  const Vec3 f = CoulombTangential::force(n, v, normal_force, damping, spring, p, dt);
  EXPECT_DOUBLE_EQ(spring.x, dt * v.x);
  EXPECT_DOUBLE_EQ(f.x, -p.tangential_stiffness * dt * v.x - damping * v.x);
  EXPECT_LT(norm(f), p.friction * normal_force);
}

TEST(TangentialRole, SlipCapsAtMuTimesNormalForceAndResetsSpring) {
  ContactParameters p = study_parameters();
  Vec3 spring{1e-3, 2e-3, 0};
  const Vec3 n{0, 0, 1}, v{0.1, 0, 0};
  const double damping = 1e-7, normal_force = 1e-6;
  const Vec3 f = CoulombTangential::force(n, v, normal_force, damping, spring, p, 1e-7);
  EXPECT_NEAR(norm(f), p.friction * normal_force, 1e-18);
  const Vec3 reproduced = -p.tangential_stiffness * spring - damping * v;
  EXPECT_NEAR(norm(reproduced - f), 0.0, 1e-18);
}

TEST(TangentialRole, SpringTurnsIntoNewTangentPlaneKeepingLength) {
  const Vec3 spring{3e-6, 0, 4e-6};
  const Vec3 n{0, 0, 1};
  const Vec3 turned = project_keeping_length(spring, n);
  EXPECT_NEAR(norm(turned), norm(spring), 1e-18);
  EXPECT_NEAR(dot(turned, n), 0.0, 1e-20);
  EXPECT_GT(turned.x, 0.0);
}

TEST(RollingRole, CoulombMomentIsCappedAtMuRTimesNormalForce) {
  ContactParameters p = study_parameters();
  Vec3 spring{};
  const Vec3 n{0, 0, 1};
  const Vec3 rolling_velocity{0.05, 0, 0};
  const double normal_force = 1e-7;
  Vec3 f{};
  for (int k = 0; k < 1000; ++k)
    f = CoulombRolling::force(n, rolling_velocity, normal_force, spring, p, 1e-7);
  EXPECT_NEAR(norm(f), p.rolling_friction * normal_force, 1e-20);
  EXPECT_LT(f.x, 0.0);  // opposes the rolling velocity
}

TEST(RollingRole, ViscousIsLinearAtLowSpeedAndCoulombAtHighSpeed) {
  ContactParameters p = study_parameters();
  Vec3 unused{};
  const Vec3 n{0, 0, 1};
  const double fn = 1e-7, limit = p.rolling_friction * fn;
  const double v_slow = 1e-3 * p.rolling_reference_speed, v_fast = 1e3 * p.rolling_reference_speed;
  const Vec3 slow = ViscousRolling::force(n, {v_slow, 0, 0}, fn, unused, p, 1e-7);
  const Vec3 fast = ViscousRolling::force(n, {v_fast, 0, 0}, fn, unused, p, 1e-7);
  EXPECT_NEAR(slow.x, -limit * v_slow / p.rolling_reference_speed, 1e-6 * limit);
  EXPECT_NEAR(fast.x, -limit, 1e-6 * limit);
}

TEST(AdhesionRole, DmtPullOffVanDerWaalsTailAndCutoff) {
  const ContactParameters p = study_parameters();
  const double r = 7.5e-6;
  const double pull_off = 4 * pi * 0.64e-3 * r;
  EXPECT_DOUBLE_EQ(DmtAdhesion::force(-1e-7, r, p), pull_off);  // in overlap: saturated
  EXPECT_DOUBLE_EQ(DmtAdhesion::force(p.saturation_gap, r, p), pull_off);
  const double g = 20e-9;
  EXPECT_DOUBLE_EQ(DmtAdhesion::force(g, r, p), 40e-20 * r / (6 * g * g));
  EXPECT_GT(DmtAdhesion::force(0.01 * r * 0.999, r, p), 0.0);
  EXPECT_EQ(DmtAdhesion::force(0.01 * r * 1.001, r, p), 0.0);
}

TEST(ContactLaw, ForcesAndTorquesOfAnObliqueContact) {
  using Law = SpringDashpotLaw<true, CoulombRolling, DmtAdhesion>;
  const ContactParameters p = study_parameters();
  ContactHistory h{};
  const double r = 15e-6, overlap = 1e-7;
  const ContactGeometry g{{1, 0, 0}, -overlap, r / 2, std::sqrt(1e-11), r - overlap / 2, r - overlap / 2};
  const ContactMotion m{{0.01, 0.002, 0}, {}, {}, {}};
  const ContactResult res = Law::evaluate(g, m, h, p, 1e-7);
  // Normal: spring + dashpot + saturated adhesion along the line of centres.
  const double damping = p.damping_factor * std::sqrt(1e-11);
  const double fn = p.normal_stiffness * overlap + damping * 0.01;
  EXPECT_NEAR(res.force_i.x, -fn + 4 * pi * p.surface_energy * r / 2, 1e-15);
  // Tangential force on i opposes i's sliding (+y); torques are equal for equal levers.
  EXPECT_LT(res.force_i.y, 0.0);
  EXPECT_NEAR(res.torque_i.z, g.lever_i * res.force_i.y, 1e-24);
  EXPECT_NEAR(res.torque_j.z, res.torque_i.z, 1e-24);
}

}  // namespace
}  // namespace spreadsim::dem
