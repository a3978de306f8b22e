// Each role of the contact law against its formula (DESIGN.md section 3).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dem/contact_law.hpp"

namespace spreadsim::dem {
namespace {

constexpr double pi = std::numbers::pi;

ContactParameters study_parameters() {
  return derive_contact_parameters(Material{});
}

TEST(ContactParameters, StiffnessRatioAndDampingFollowTheirFormulas) {
  const Material m;
  const ContactParameters p = derive_contact_parameters(m);
  const double kappa = (1 - 0.342) / (1 - 0.171);
  EXPECT_DOUBLE_EQ(p.tangential_stiffness, kappa * 0.34);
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

// A pair of one material has that material's constants, bit for bit.
void expect_same_constants(const ContactParameters& a, const ContactParameters& b) {
  EXPECT_EQ(a.normal_stiffness, b.normal_stiffness);
  EXPECT_EQ(a.tangential_stiffness, b.tangential_stiffness);
  EXPECT_EQ(a.hertz_modulus, b.hertz_modulus);
  EXPECT_EQ(a.mindlin_modulus, b.mindlin_modulus);
  EXPECT_EQ(a.damping_factor, b.damping_factor);
  EXPECT_EQ(a.tangential_damping_ratio, b.tangential_damping_ratio);
  EXPECT_EQ(a.friction, b.friction);
  EXPECT_EQ(a.rolling_friction, b.rolling_friction);
  EXPECT_EQ(a.surface_energy, b.surface_energy);
  EXPECT_EQ(a.hamaker, b.hamaker);
  EXPECT_EQ(a.saturation_gap, b.saturation_gap);
}

Material hertz_material();

TEST(MaterialPair, APairOfOneMaterialHasItsConstants) {
  expect_same_constants(derive_pair_parameters(Material{}, Material{}),
                        derive_contact_parameters(Material{}));
  expect_same_constants(derive_pair_parameters(hertz_material(), hertz_material()),
                        derive_contact_parameters(hertz_material()));
}

TEST(MaterialPair, UnsetValuesFollowFromTheTwoMaterials) {
  const Material powder = hertz_material();
  Material coating = powder;
  coating.youngs_modulus_pa = 3e9;
  coating.poisson_ratio = 0.45;
  coating.normal_stiffness_n_m = 1.0;
  coating.restitution = 0.9;
  coating.friction = 0.1;
  coating.rolling_friction = 0.2;
  coating.surface_energy_j_m2 = 0.04e-3;
  coating.hamaker_j = 10e-20;
  const ContactParameters p = derive_pair_parameters(powder, coating);
  const double e_star = 1.0 / ((1 - 0.09) / 1e9 + (1 - 0.45 * 0.45) / 3e9);
  const double g_star = 1.0 / ((2 - 0.3) * 2 * 1.3 / 1e9 + (2 - 0.45) * 2 * 1.45 / 3e9);
  EXPECT_NEAR(p.hertz_modulus, 4.0 / 3.0 * e_star, 1e-12 * e_star);
  EXPECT_NEAR(p.mindlin_modulus, 8.0 * g_star, 1e-12 * g_star);
  EXPECT_NEAR(p.normal_stiffness, 2 * 0.34 * 1.0 / 1.34, 1e-15);  // springs in series
  EXPECT_EQ(p.friction, 0.1);                                     // the smaller
  EXPECT_EQ(p.rolling_friction, 0.07);
  EXPECT_EQ(p.damping_factor, derive_pair_parameters(powder, coating, {}).damping_factor);
  EXPECT_NEAR(p.surface_energy, std::sqrt(0.64e-3 * 0.04e-3), 1e-18);  // geometric means
  EXPECT_NEAR(p.hamaker, std::sqrt(40e-20 * 10e-20), 1e-33);
  // The restitution is the smaller, the powder's 0.4: the same damping as a pair that sets it.
  PairValues set;
  set.restitution = 0.4;
  EXPECT_EQ(derive_pair_parameters(powder, coating, set).damping_factor, p.damping_factor);
  set.restitution = 0.9;
  set.friction = 0.5;
  set.surface_energy_j_m2 = 0.1e-3;
  const ContactParameters given = derive_pair_parameters(powder, coating, set);
  EXPECT_LT(given.damping_factor, p.damping_factor);
  EXPECT_EQ(given.friction, 0.5);
  EXPECT_EQ(given.surface_energy, 0.1e-3);
}

TEST(DefaultTimeStep, IsTheCriticalStepWithMargin) {
  Material m;
  m.normal_stiffness_n_m = 0.5;
  EXPECT_DOUBLE_EQ(default_time_step(m, 2e-12), 0.75 * 0.22 * std::sqrt(4e-12));
}

// A state with only the values a role under test reads set.
ContactState state(double overlap, double approach_speed, const Vec3& tangential_velocity = {},
                   double effective_radius = 7.5e-6) {
  ContactState s{};
  s.normal = {0, 0, 1};
  s.gap = -overlap;
  s.overlap = overlap;
  s.effective_radius = effective_radius;
  s.root_effective_mass = std::sqrt(1e-11);
  s.approach_speed = approach_speed;
  s.contact_velocity = tangential_velocity + approach_speed * s.normal;
  s.dt = 1e-7;
  return s;
}

TEST(NormalRole, SpringPlusDashpotAndTensionCutoff) {
  ContactParameters p = study_parameters();
  EXPECT_DOUBLE_EQ(LinearSpringDashpot::force(state(1e-7, 0.01), 1e-6, p), 0.34e-7 + 1e-8);
  // Separating fast: the dashpot would pull; with the cut-off the contact force is zero.
  EXPECT_DOUBLE_EQ(LinearSpringDashpot::force(state(1e-7, -1.0), 1e-6, p), 0.0);
  p.tension_cutoff = false;
  EXPECT_DOUBLE_EQ(LinearSpringDashpot::force(state(1e-7, -1.0), 1e-6, p), 0.34e-7 - 1e-6);
}

// Two bodies of E = 1 GPa, nu = 0.3: E* = E / (2 (1 - nu^2)), G* = E / (4 (1 + nu) (2 - nu)).
Material hertz_material() {
  Material m;
  m.normal_model = NormalModel::hertz;
  m.tangential_model = TangentialModel::mindlin;
  m.youngs_modulus_pa = 1e9;
  m.poisson_ratio = 0.3;
  return m;
}

TEST(NormalRole, HertzForceAndEnergyFollowTheirFormulas) {
  const ContactParameters p = derive_contact_parameters(hertz_material());
  const double e_star = 1e9 / (2 * (1 - 0.09));
  const double r = 7.5e-6, overlap = 2e-8;
  EXPECT_DOUBLE_EQ(p.hertz_modulus, 4.0 / 3.0 * e_star);
  EXPECT_NEAR(HertzSpringDashpot::force(state(overlap, 0.0, {}, r), 0.0, p),
              4.0 / 3.0 * e_star * std::sqrt(r) * std::pow(overlap, 1.5), 1e-12 * 1e-4);
  EXPECT_DOUBLE_EQ(HertzSpringDashpot::force(state(overlap, 0.01, {}, r), 1e-6, p),
                   HertzSpringDashpot::force(state(overlap, 0.0, {}, r), 0.0, p) + 1e-8);
  // The energy is the work of the elastic force: F = dE/d(delta).
  const double h = 1e-12;
  const double slope = (HertzSpringDashpot::energy(overlap + h, r, p) -
                        HertzSpringDashpot::energy(overlap - h, r, p)) /
                       (2 * h);
  EXPECT_NEAR(slope, HertzSpringDashpot::force(state(overlap, 0.0, {}, r), 0.0, p), 1e-6 * slope);
  EXPECT_EQ(HertzSpringDashpot::force(state(-1e-9, 0.0, {}, r), 0.0, p), 0.0);  // apart
}

TEST(DampingRole, LinearIsOneCoefficientHertzGrowsWithTheContactRadius) {
  const ContactParameters linear = study_parameters();
  const DampingCoefficients d = LinearRestitutionDamping::coefficients(state(1e-7, 0.0), linear);
  EXPECT_DOUBLE_EQ(d.normal, linear.damping_factor * std::sqrt(1e-11));
  EXPECT_EQ(d.tangential, d.normal);
  const ContactParameters p = derive_contact_parameters(hertz_material());
  const DampingCoefficients small = HertzRestitutionDamping::coefficients(state(1e-8, 0.0), p);
  const DampingCoefficients large = HertzRestitutionDamping::coefficients(state(16e-8, 0.0), p);
  EXPECT_NEAR(large.normal / small.normal, 2.0, 1e-12);  // d_n ~ delta^(1/4)
  // d_t / d_n = sqrt(S_t / S_n) = sqrt(8 G* / (2 E*)) = sqrt(2 (1 - nu) / (2 - nu)).
  EXPECT_NEAR(small.tangential / small.normal, std::sqrt(2 * 0.7 / 1.7), 1e-12);
  EXPECT_EQ(HertzRestitutionDamping::coefficients(state(-1e-9, 0.0), p).normal, 0.0);
}

TEST(HertzDamping, CoefficientIsZeroForElasticAndGrowsAsRestitutionFalls) {
  EXPECT_EQ(hertz_damping_coefficient(1.0, true), 0.0);
  double previous = 0.0;
  for (const double e : {0.9, 0.6, 0.3, 0.1}) {
    const double c = hertz_damping_coefficient(e, true);
    EXPECT_GT(c, previous) << e;
    previous = c;
  }
  EXPECT_THROW(hertz_damping_coefficient(0.0, true), std::invalid_argument);
}

TEST(TangentialRole, MindlinStiffnessIsEightGStarTimesTheContactRadius) {
  const ContactParameters p = derive_contact_parameters(hertz_material());
  const double g_star = 1e9 / (4 * 1.3 * 1.7);
  const double r = 7.5e-6, overlap = 4e-8;
  EXPECT_NEAR(MindlinTangential::stiffness(state(overlap, 0.0, {}, r), p),
              8 * g_star * std::sqrt(r * overlap), 1e-9 * 8 * g_star * std::sqrt(r * overlap));
  EXPECT_EQ(MindlinTangential::stiffness(state(-1e-9, 0.0, {}, r), p), 0.0);
}

// Sliding with a dashpot stronger than mu F_n: the force is mu F_n against the slide, and the
// spring keeps pointing along the slide (its force against it) at every stiffness the overlap
// gives.
TEST(TangentialRole, MindlinSlidesAtTheCoulombLimitWhateverTheDashpot) {
  const ContactParameters p = derive_contact_parameters(hertz_material());
  const Vec3 v{0.5, 0, 0};
  const double normal_force = 1e-6, damping = 1e-5;  // d_t |v_t| = 5 mu F_n
  Vec3 spring{};
  for (const double overlap : {1e-9, 2e-9, 4e-9, 3e-9, 1e-9}) {
    const Vec3 f =
        MindlinTangential::force(state(overlap, 0.0, v), normal_force, damping, spring, p);
    EXPECT_NEAR(f.x, -p.friction * normal_force, 1e-12 * normal_force) << overlap;
    EXPECT_GT(spring.x, 0.0) << overlap;
    EXPECT_NEAR(-MindlinTangential::stiffness(state(overlap, 0.0), p) * spring.x,
                -p.friction * normal_force, 1e-12 * normal_force);
  }
}

TEST(TangentialRole, SticksElasticallyBelowTheCoulombLimit) {
  ContactParameters p = study_parameters();
  Vec3 spring{};
  const Vec3 v{1e-4, 0, 0};  // in the plane of the state's normal, z
  const double dt = 1e-7, damping = 1e-7, normal_force = 1e-6;  // dt: the state's step
  const Vec3 f = LinearTangential::force(state(1e-7, 0.0, v), normal_force, damping, spring, p);
  EXPECT_DOUBLE_EQ(spring.x, dt * v.x);
  EXPECT_DOUBLE_EQ(f.x, -p.tangential_stiffness * dt * v.x - damping * v.x);
  EXPECT_LT(norm(f), p.friction * normal_force);
}

TEST(TangentialRole, SlipCapsAtMuTimesNormalForceAndResetsSpring) {
  ContactParameters p = study_parameters();
  Vec3 spring{1e-3, 2e-3, 0};
  const Vec3 v{0.1, 0, 0};
  const double damping = 1e-7, normal_force = 1e-6;
  const Vec3 f = LinearTangential::force(state(1e-7, 0.0, v), normal_force, damping, spring, p);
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

// A state whose rolling velocity R* n x (w_i - w_j) is `rolling_velocity` (normal along z, R* = 1).
ContactState rolling(const Vec3& n, const Vec3& rolling_velocity) {
  ContactState s = state(1e-7, 0.0, {}, 1.0);
  s.normal = n;
  s.spin_difference = cross(rolling_velocity, n);  // n x (v x n) = v for v in the plane
  return s;
}

TEST(RollingRole, CoulombMomentIsCappedAtMuRTimesNormalForce) {
  ContactParameters p = study_parameters();
  Vec3 spring{};
  const Vec3 n{0, 0, 1};
  const Vec3 rolling_velocity{0.05, 0, 0};
  const double normal_force = 1e-7;
  Vec3 f{};
  for (int k = 0; k < 1000; ++k)
    f = CoulombRolling::force(rolling(n, rolling_velocity), normal_force, p.tangential_stiffness,
                              spring, p);
  EXPECT_NEAR(norm(f), p.rolling_friction * normal_force, 1e-20);
  EXPECT_LT(f.x, 0.0);  // opposes the rolling velocity
}

TEST(RollingRole, ViscousIsLinearAtLowSpeedAndCoulombAtHighSpeed) {
  ContactParameters p = study_parameters();
  Vec3 unused{};
  const Vec3 n{0, 0, 1};
  const double fn = 1e-7, limit = p.rolling_friction * fn;
  const double v_slow = 1e-3 * p.rolling_reference_speed, v_fast = 1e3 * p.rolling_reference_speed;
  const Vec3 slow = ViscousRolling::force(rolling(n, {v_slow, 0, 0}), fn, 0.0, unused, p);
  const Vec3 fast = ViscousRolling::force(rolling(n, {v_fast, 0, 0}), fn, 0.0, unused, p);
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
  using Law = SpringDashpotLaw<CoulombRolling, DmtAdhesion>;
  const ContactParameters p = study_parameters();
  ContactHistory h{};
  const double r = 15e-6, overlap = 1e-7;
  const ContactGeometry g{{1, 0, 0},        -overlap,        r / 2,
                          std::sqrt(1e-11), r - overlap / 2, r - overlap / 2};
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
