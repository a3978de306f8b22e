// Particle contact with triangle-mesh bodies: equal to the analytic plane, one contact at shared
// edges, surface velocity of moving and rotating bodies, and the load on the body.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "geometry/shapes.hpp"
#include "test_support.hpp"

namespace spreadsim::dem {
namespace {

constexpr double radius = 15e-6;

MeshWall floor_mesh(const Material& m, motion::BodyMotion motion = {}) {
  // Two triangles sharing the diagonal (0,0)-(1,1) mm, normal +z.
  auto surface = std::make_shared<geometry::MeshIndex>(
      geometry::make_rectangle({0, 0, 0}, {1e-3, 0, 0}, {0, 1e-3, 0}), 4 * radius);
  return {"floor", surface, std::move(motion), m.friction, 1.0};
}

// A particle dropped obliquely onto the floor, either a plane wall or the mesh rectangle, landing
// on the rectangle's diagonal where its two triangles meet.
ParticleStore drop(bool as_mesh) {
  Material m;  // the study's law, adhesion included
  ParticleStore p;
  p.add(1, {0.5e-3, 0.5e-3, radius + 2e-6}, radius, 4430.0, {0.02, -0.01, -0.05});
  auto settings = test::box_settings(m, 1e-3, false, {0, 0, -9.81});
  std::vector<PlaneWall> planes;
  std::vector<MeshWall> meshes;
  if (as_mesh)
    meshes.push_back(floor_mesh(m));
  else
    planes.push_back({{0, 0, 0}, {0, 0, 1}, {}, m.friction, 1.0});
  Simulation sim(settings, std::move(p), planes, meshes);
  sim.run(3000);
  return sim.particles();
}

TEST(MeshContact, RectangleMeshActsExactlyLikeThePlaneAlsoOnItsSharedEdge) {
  const ParticleStore plane = drop(false), mesh = drop(true);
  EXPECT_LT(plane.position[0].z, radius);  // it landed and stuck (adhesion)
  EXPECT_NEAR(norm(mesh.position[0] - plane.position[0]), 0.0, 1e-15);
  EXPECT_NEAR(norm(mesh.velocity[0] - plane.velocity[0]), 0.0, 1e-12);
  EXPECT_NEAR(norm(mesh.angular_velocity[0] - plane.angular_velocity[0]), 0.0, 1e-6);
}

TEST(MeshContact, RestingParticleLoadsTheBodyWithItsWeightAndAdhesionBalance) {
  Material m = test::plain_material(0.3);
  m.friction = 0.5;
  ParticleStore p;
  p.add(1, {0.3e-3, 0.3e-3, radius}, radius, 4430.0);
  Simulation sim(test::box_settings(m, 1e-3, false, {0, 0, -9.81}), std::move(p), {},
                 {floor_mesh(m)});
  sim.run(20000);
  const double weight = test::sphere_mass(radius) * 9.81;
  EXPECT_NEAR(sim.mesh_loads()[0].force.z, -weight, 1e-3 * weight);
  EXPECT_NEAR(sim.particles().velocity[0].z, 0.0, 1e-6);
}

TEST(MeshContact, RisingPistonCarriesTheParticleAtItsSpeed) {
  Material m = test::plain_material(0.3);
  motion::BodyMotion lift;
  lift.translations.push_back(motion::Traverse{{0, 0, 0.01}, 0.0, 1.0});
  ParticleStore p;
  p.add(1, {0.3e-3, 0.3e-3, radius}, radius, 4430.0);
  Simulation sim(test::box_settings(m, 1e-3, false, {0, 0, -9.81}), std::move(p), {},
                 {floor_mesh(m, lift)});
  sim.run(static_cast<std::int64_t>(0.01 / sim.time_step()));
  EXPECT_NEAR(sim.particles().velocity[0].z, 0.01, 1e-4);
  EXPECT_NEAR(sim.particles().position[0].z, radius + 0.01 * sim.time(), 2e-6);
}

TEST(MeshContact, RotatingRollerDragsAParticleOnItsTopAlongItsSurfaceVelocity) {
  // omega > 0 about +y moves the roller's top towards +x and its bottom towards -x.
  Material m = test::plain_material(0.3);
  m.friction = 0.8;
  m.tension_cutoff = true;
  const double r = 0.5e-3, omega = 20.0;
  motion::BodyMotion spin;
  spin.origin = {0.5e-3, 0.0, 0.2e-3};
  spin.rotations.push_back(motion::Rotation{omega, {}});
  auto surface = std::make_shared<geometry::MeshIndex>(geometry::make_roller(2 * r, 125, 0.0, 1e-3),
                                                       4 * radius);
  ParticleStore p;
  p.add(1, {0.5e-3, 0.5e-3, 0.2e-3 + r + radius}, radius, 4430.0);
  Simulation sim(test::box_settings(m, 1e-3, false, {0, 0, -9.81}), std::move(p), {},
                 {{"roller", surface, spin, m.friction, 1.0}});
  sim.run(500);  // landed (the top face lies 0.16 um below the circle), still accelerating
  EXPECT_LT(sim.mesh_loads()[0].torque.y, 0.0);  // friction from the particle brakes the roller
  sim.run(2000);
  EXPECT_GT(sim.particles().velocity[0].x, 0.0);
  EXPECT_LT(sim.particles().velocity[0].x, omega * r * 1.01);
}

TEST(MeshContact, EdgeOfTwoRollerFacesGivesOneContact) {
  // A particle pressed onto the corner line between two segments feels one normal force, the
  // same as when it is pressed onto the middle of a face.
  Material m = test::plain_material(0.3);
  const double r = 0.5e-3;
  auto surface =
      std::make_shared<geometry::MeshIndex>(geometry::make_roller(2 * r, 8, 0.0, 1e-3), 4 * radius);
  const auto load_at = [&](double phi) {
    ParticleStore p;
    const double centre = r + radius - 1e-7;  // 0.1 um into the corner
    p.add(1, {centre * std::cos(phi), 0.5e-3, centre * std::sin(phi)}, radius, 4430.0);
    Simulation sim(test::box_settings(m, 2e-3, false), std::move(p), {},
                   {{"roller", surface, {}, 0.0, 1.0}});
    return norm(sim.mesh_loads()[0].force);
  };
  const double corner = load_at(0.0);  // corners of the 8-gon sit at multiples of 45 degrees
  EXPECT_NEAR(corner, 0.34 * 1e-7, 1e-3 * 0.34 * 1e-7);
}

// Normal load of a particle pressed `overlap` into the circle of radius r at angle phi (in the
// x-z plane) by a body of the given surface.
// A small box around `where`: the roller is large, the particle's neighbourhood is not.
SimulationSettings settings_around(const Material& m, const Vec3& where) {
  SimulationSettings s = test::box_settings(m, 1e-3, false);
  s.domain.min = where - Vec3{0.2e-3, 0.2e-3, 0.2e-3};
  s.domain.max = where + Vec3{0.2e-3, 0.2e-3, 0.2e-3};
  return s;
}

double pressed_load(const BodySurface& surface, double r, double phi, double overlap) {
  Material m = test::plain_material(0.3);
  ParticleStore p;
  const double centre = r + radius - overlap;
  const Vec3 where{centre * std::cos(phi), 0.5e-3, centre * std::sin(phi)};
  p.add(1, where, radius, 4430.0);
  Simulation sim(settings_around(m, where), std::move(p), {}, {{"tool", surface, {}, 0.0, 1.0}});
  return norm(sim.mesh_loads()[0].force);
}

TEST(MeshContact, SegmentedRollerMatchesTheAnalyticCylinderWithinItsSagitta) {
  // The study's roller: 10 mm, 125 segments, corners on the circle. The analytic cylinder is
  // exact; the mesh agrees at a corner and lies the sagitta R (1 - cos(pi / 125)) = 1.58 um
  // inside mid-face, which is the stated tolerance of the segmented roller.
  const double r = 5e-3, k = 0.34;
  const auto mesh = std::make_shared<const geometry::MeshIndex>(
      geometry::make_roller(2 * r, 125, 0.0, 1e-3), 4 * radius);
  const BodySurface cylinder = geometry::Cylinder{r};
  const double sagitta = r * (1.0 - std::cos(std::numbers::pi / 125));
  ASSERT_NEAR(sagitta, 1.579e-6, 1e-9);
  const Vec3 corner = mesh->mesh().vertices[0];
  const double corner_angle = std::atan2(corner.z, corner.x);
  const double face_angle = corner_angle + std::numbers::pi / 125;  // middle of the face next to it
  const double overlap = 3e-6;
  for (const double phi : {corner_angle, face_angle})
    EXPECT_NEAR(pressed_load(cylinder, r, phi, overlap), k * overlap, 1e-9 * k * overlap) << phi;
  EXPECT_NEAR(pressed_load(mesh, r, corner_angle, overlap), k * overlap, 1e-6 * k * overlap);
  EXPECT_NEAR(pressed_load(mesh, r, face_angle, overlap), k * (overlap - sagitta),
              1e-3 * k * overlap);
}

TEST(MeshContact, ParticleBouncesOffTheCylinderAsOffAPlane) {
  // Normal impact on the top of the analytic cylinder: the law sees a wall (R* = R_i), so the
  // particle rebounds exactly as from the plane tangent there.
  Material m = test::plain_material(0.3);
  const double r = 5e-3, v = 0.05;
  const Vec3 start{0.0, 0.5e-3, r + radius + 1e-6};
  const auto rebound = [&](bool cylinder) {
    ParticleStore p;
    p.add(1, start, radius, 4430.0, {0.0, 0.0, -v});
    std::vector<PlaneWall> planes;
    std::vector<MeshWall> bodies;
    if (cylinder)
      bodies.push_back({"tool", geometry::Cylinder{r}, {}, 0.0, 1.0});
    else
      planes.push_back({{0, 0, r}, {0, 0, 1}, {}, 0.0, 1.0});
    Simulation sim(settings_around(m, start), std::move(p), planes, bodies);
    sim.run(400);
    return sim.particles().velocity[0];
  };
  const Vec3 on_cylinder = rebound(true), on_plane = rebound(false);
  EXPECT_GT(on_cylinder.z, 0.25 * v);  // e = 0.3 up to the coarse step's error
  EXPECT_NEAR(on_cylinder.z, on_plane.z, 1e-12 * v);
  EXPECT_NEAR(on_cylinder.x, 0.0, 1e-15);
}

TEST(MeshContact, CentreSqueezedThroughTheRollerDeeperThanItsReachIsPushedBackOut) {
  // Under a roller a crowded layer can press a fine particle's centre through the surface,
  // deeper than its own radius: it must still be pushed out below, not left to cross the roller.
  Material m = test::plain_material(0.3);
  const double r = 0.5e-3, small = 8e-6, depth = 12e-6;
  const auto roller = std::make_shared<const geometry::MeshIndex>(
      geometry::make_roller(2 * r, 125, 0.0, 1e-3), 4 * radius);
  const double face_angle =
      -std::numbers::pi / 2 + std::numbers::pi / 125 * 0.37;  // on the bottom, off-centre
  const Vec3 bottom =
      r * std::cos(std::numbers::pi / 125) * Vec3{std::cos(face_angle), 0.0, std::sin(face_angle)};
  const Vec3 centre = Vec3{bottom.x, 0.5e-3, bottom.z} + Vec3{0.0, 0.0, depth};
  const auto hit = surface_contact(*roller, centre, small);
  ASSERT_TRUE(hit);
  EXPECT_LT(hit->centre_distance, -small);
  EXPECT_GT(hit->normal.z, 0.99);  // the law pushes along -normal: down, out of the roller

  ParticleStore p;
  p.add(1, centre, small, 4430.0);
  Simulation sim(settings_around(m, centre), std::move(p), {}, {{"roller", roller, {}, 0.0, 1.0}});
  sim.run(3000);
  const Vec3 end = sim.particles().position[0];
  EXPECT_GT(std::hypot(end.x, end.z), r);  // outside the circle through the corners
  EXPECT_LT(sim.particles().velocity[0].z, 0.0);
}

// A centre behind a body's surface, a little deeper than the mesh index answers, rising towards
// it: with candidate lists and without, it is pushed back at the same step. The candidates look
// as deep as the index answers when they are found; the force loop looks a skin less deep, the
// most the centre and the surface can close on each other before they are found again.
ParticleStore rising_from_behind(bool candidate_lists) {
  Material m = test::plain_material(0.3);
  const Vec3 where{0.5e-3, 0.5e-3, 0.0};
  SimulationSettings s = settings_around(m, where);
  s.gravity = {};
  s.neighbours.skin = 8e-6;
  s.candidate_lists = candidate_lists;
  const double depth = 4 * radius + 0.3 * s.neighbours.skin;  // the index answers to 4 radii
  ParticleStore p;
  p.add(1, where - Vec3{0, 0, depth}, radius, 4430.0, {0.0, 0.0, 0.1});
  Simulation sim(s, std::move(p), {}, {floor_mesh(m)});
  sim.run(2000);
  return sim.particles();
}

TEST(MeshContact, ACentreRisingFromBehindASurfaceIsSeenWithAndWithoutCandidateLists) {
  const ParticleStore with = rising_from_behind(true), without = rising_from_behind(false);
  EXPECT_GT(with.velocity[0].z, 1.0);  // pushed out to the front of the surface
  test::expect_same_particles(with, without);
}

TEST(MeshContact, CentrePressedOntoAConcaveEdgeIsPushedOutOfTheCorner) {
  // A floor meeting a riser (a raised plate edge): a centre just behind the corner line sees
  // its closest point on the edge and must be pushed out into the open corner.
  geometry::TriangleMesh step = geometry::make_rectangle({-1e-3, 0, 0}, {1e-3, 0, 0}, {0, 1e-3, 0});
  step.append(geometry::make_rectangle({0, 0, 0}, {0, 0, 0.2e-3}, {0, 1e-3, 0}));
  const auto surface = std::make_shared<const geometry::MeshIndex>(step, 4 * radius);
  const auto hit = surface_contact(*surface, {1e-6, 0.5e-3, -1e-6}, radius);
  ASSERT_TRUE(hit);
  EXPECT_LT(hit->centre_distance, 0.0);
  EXPECT_NEAR(hit->normal.x, std::sqrt(0.5), 1e-12);  // pushed along -normal: to -x and +z
  EXPECT_NEAR(hit->normal.z, -std::sqrt(0.5), 1e-12);
}

TEST(MeshContact, ParticleOverTheTopEdgeOfAWallIsNotInsideIt) {
  // The reservoir's back wall faces the powder (+x) and ends at z = 0.1 mm. Powder on the frame
  // behind it, over its top edge, touches that edge from outside or not at all.
  const auto wall = std::make_shared<const geometry::MeshIndex>(
      geometry::make_rectangle({0, 0, -1e-3}, {0, 1e-3, 0}, {0, 0, 1.1e-3}), 4 * radius);
  ASSERT_NEAR(wall->normal(0).x, 1.0, 1e-12);
  EXPECT_FALSE(surface_contact(*wall, {-10e-6, 0.5e-3, 0.13e-3}, radius));
  const auto touching = surface_contact(*wall, {-5e-6, 0.5e-3, 0.105e-3}, radius);
  ASSERT_TRUE(touching);
  EXPECT_NEAR(touching->centre_distance, std::sqrt(50.0) * 1e-6, 1e-12);
  EXPECT_NEAR(touching->normal.x, std::sqrt(0.5),
              1e-9);  // from the centre to the edge: pushed back
  EXPECT_NEAR(touching->normal.z, -std::sqrt(0.5), 1e-9);
}

// A roller that traverses and spins through a gas of particles bouncing on a floor, run with and
// without candidate lists: the lists must only skip particles that cannot touch it.
struct RollerSweep {
  ParticleStore particles;
  BodyLoad load;
  double load_seen = 0.0;  // sum of |force| over the sampled steps: it did touch particles
  std::size_t candidates = 0;
};

RollerSweep sweep_roller(bool candidate_lists) {
  Material m = test::plain_material(0.5);
  m.friction = 0.5;
  m.surface_energy_j_m2 = 0.64e-3;  // adhesion widens the reach
  SimulationSettings s = test::box_settings(m, 1e-3, true, {0, 0, -9.81});
  s.domain.periodic = {true, true, false};
  s.candidate_lists = candidate_lists;
  motion::BodyMotion sweep;
  sweep.origin = {0.1e-3, 0.0, 0.25e-3};
  sweep.translations.push_back(motion::Traverse{{0.2, 0, 0}, 0.0, 1.0});
  sweep.rotations.push_back(motion::Rotation{-150.0, {}});
  auto roller = std::make_shared<const geometry::MeshIndex>(
      geometry::make_roller(0.3e-3, 40, 0.0, 1e-3), 4 * radius);
  Simulation sim(s, test::random_gas(300, 1e-3, 7, 0.2),
                 {{{0, 0, 0}, {0, 0, 1}, {}, m.friction, 1.0}},
                 {{"roller", roller, sweep, m.friction, 1.0}});
  RollerSweep out;
  for (int chunk = 0; chunk < 30; ++chunk) {
    sim.run(100);
    out.load_seen += norm(sim.mesh_loads()[0].force);
  }
  out.particles = sim.particles();
  out.load = sim.mesh_loads()[0];
  out.candidates = sim.candidate_count(1);
  return out;
}

TEST(MeshContact, CandidateListsChangeNothingButHowManyParticlesABodyChecks) {
  const RollerSweep with = sweep_roller(true), without = sweep_roller(false);
  ASSERT_GT(with.load_seen, 0.0);
  EXPECT_EQ(with.load_seen, without.load_seen);
  EXPECT_EQ(with.load.force, without.load.force);
  EXPECT_EQ(with.load.torque, without.load.torque);
  test::expect_same_particles(with.particles, without.particles);
  EXPECT_EQ(without.candidates, without.particles.size());
  EXPECT_GT(with.candidates, 0u);
  EXPECT_LT(with.candidates, with.particles.size() / 2);
}

}  // namespace
}  // namespace spreadsim::dem
