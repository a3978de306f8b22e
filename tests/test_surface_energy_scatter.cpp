// Surface energies that differ from particle to particle: the draws have the mean, spread and
// bounds asked for and depend on the seed and the id alone; in the engine a pair holds at the DMT
// overlap of its own surface energy gamma sqrt(f_i f_j), and a particle hangs under a ceiling up
// to the critical gravity of gamma sqrt(f_i); a restored run continues the same run.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <vector>

#include "core/binary_archive.hpp"
#include "geometry/mesh_index.hpp"
#include "geometry/shapes.hpp"
#include "test_support.hpp"

namespace spreadsim::dem {
namespace {

constexpr double radius = 15e-6;

SurfaceEnergyScatter scatter(ScatterDistribution distribution, double cv) {
  SurfaceEnergyScatter s;
  s.distribution = distribution;
  s.cv = cv;
  return s;
}

struct Moments {
  double mean = 0.0, cv = 0.0, lowest = 1e300, highest = -1e300;
};

Moments moments_of(const SurfaceEnergyScatter& s, int count) {
  Moments m;
  double sum = 0.0, sum_squares = 0.0;
  for (int id = 1; id <= count; ++id) {
    const double f = surface_energy_factor(s, id);
    sum += f;
    sum_squares += f * f;
    m.lowest = std::min(m.lowest, f);
    m.highest = std::max(m.highest, f);
  }
  m.mean = sum / count;
  m.cv = std::sqrt(sum_squares / count - m.mean * m.mean) / m.mean;
  return m;
}

TEST(SurfaceEnergyScatter, DrawsHaveMeanOneTheAskedSpreadAndTheirBounds) {
  // 200,000 draws: the standard error of the mean is cv / 450.
  const Moments lognormal = moments_of(scatter(ScatterDistribution::lognormal, 0.5), 200000);
  EXPECT_NEAR(lognormal.mean, 1.0, 0.005);
  EXPECT_NEAR(lognormal.cv, 0.5, 0.01);
  EXPECT_GT(lognormal.lowest, 0.0);
  const Moments normal = moments_of(scatter(ScatterDistribution::normal, 0.2), 200000);
  EXPECT_NEAR(normal.mean, 1.0, 0.002);
  EXPECT_NEAR(normal.cv, 0.2, 0.004);
  // A wide normal goes below zero: clamped to the least factor.
  SurfaceEnergyScatter wide = scatter(ScatterDistribution::normal, 1.0);
  wide.min_factor = 0.05;
  wide.max_factor = 2.0;
  const Moments clamped = moments_of(wide, 20000);
  EXPECT_EQ(clamped.lowest, 0.05);
  EXPECT_EQ(clamped.highest, 2.0);
  EXPECT_EQ(surface_energy_factor({}, 7), 1.0);  // no scatter
}

TEST(SurfaceEnergyScatter, ADrawDependsOnTheSeedAndTheIdAlone) {
  const SurfaceEnergyScatter s = scatter(ScatterDistribution::lognormal, 1.0);
  SurfaceEnergyScatter other_seed = s;
  other_seed.seed = 2;
  EXPECT_EQ(surface_energy_factor(s, 42), surface_energy_factor(s, 42));
  EXPECT_NE(surface_energy_factor(s, 42), surface_energy_factor(s, 43));
  EXPECT_NE(surface_energy_factor(s, 42), surface_energy_factor(other_seed, 42));
  const std::vector<std::int64_t> ids{5, 9, 2}, reversed{2, 9, 5};
  const std::vector<double> roots = surface_energy_roots(s, ids),
                            back = surface_energy_roots(s, reversed);
  EXPECT_EQ(roots[0], back[2]);
  EXPECT_EQ(roots[2], back[0]);
  EXPECT_DOUBLE_EQ(roots[1] * roots[1], surface_energy_factor(s, 9));
}

Material scattered_material(double cv) {
  Material m;
  m.rolling_friction = 0.0;
  m.surface_energy_scatter = scatter(ScatterDistribution::lognormal, cv);
  return m;
}

// Two particles in adhesive contact (as Adhesion.PairSettlesAtTheDmtEquilibriumOverlap): the pair
// is held where k delta = 4 pi gamma sqrt(f_1 f_2) R*, whichever index each particle has.
TEST(SurfaceEnergyScatter, APairSettlesAtTheDmtOverlapOfItsOwnSurfaceEnergy) {
  const Material m = scattered_material(1.0);
  const double f1 = surface_energy_factor(m.surface_energy_scatter, 5);
  const double f2 = surface_energy_factor(m.surface_energy_scatter, 6);
  ASSERT_GT(std::sqrt(f1 * f2), 2.0);  // the seed gives these two more than twice the mean
  const double expected =
      4 * std::numbers::pi * m.surface_energy_j_m2 * std::sqrt(f1 * f2) * (radius / 2) / 0.34;
  for (const bool swapped : {false, true}) {
    ParticleStore p;
    p.add(swapped ? 6 : 5, {400e-6, 500e-6, 500e-6}, radius, 4430.0);
    p.add(swapped ? 5 : 6, {400e-6 + 2 * radius, 500e-6, 500e-6}, radius, 4430.0);
    Simulation sim(test::box_settings(m, 1e-3, false), std::move(p), {});
    sim.run(20000);
    const auto& q = sim.particles();
    const double overlap = 2 * radius - norm(q.position[1] - q.position[0]);
    EXPECT_NEAR(overlap, expected, 1e-3 * expected) << "swapped " << swapped;
  }
}

// Under a ceiling of the powder's material the particle's contact has gamma sqrt(f_1): it hangs
// below the critical gravity 4 pi gamma sqrt(f_1) R / m and falls above it, under a plane wall
// and under a body's mesh alike (their contacts fill batches of their own).
TEST(SurfaceEnergyScatter, AParticleHangsUnderACeilingByTheRootOfItsFactor) {
  const Material m = scattered_material(1.0);
  const double f = surface_energy_factor(m.surface_energy_scatter, 1);
  ASSERT_LT(std::sqrt(f), 0.9);  // 0.74: the ceiling holds less than the mean particle
  const double critical = 4 * std::numbers::pi * std::sqrt(f) * m.surface_energy_j_m2 * radius /
                          test::sphere_mass(radius);
  constexpr double ceiling = 900e-6;
  const auto drop_after = [&](double gravity, bool mesh) {
    ParticleStore p;
    p.add(1, {500e-6, 500e-6, ceiling - radius}, radius, 4430.0);
    std::vector<PlaneWall> planes;
    std::vector<MeshWall> bodies;
    if (mesh)
      bodies.push_back(
          {"ceiling",
           std::make_shared<geometry::MeshIndex>(
               geometry::make_rectangle({0, 0, ceiling}, {0, 1e-3, 0}, {1e-3, 0, 0}), 4 * radius),
           {},
           m.friction,
           1.0});
    else
      planes.push_back({{0, 0, ceiling}, {0, 0, -1}, {}, m.friction, 1.0});
    Simulation sim(test::box_settings(m, 1e-3, false, {0, 0, -gravity}), std::move(p),
                   std::move(planes), std::move(bodies));
    sim.run(static_cast<std::int64_t>(2e-3 / sim.time_step()));
    return ceiling - radius - sim.particles().position[0].z;
  };
  for (const bool mesh : {false, true}) {
    EXPECT_LT(std::abs(drop_after(0.95 * critical, mesh)), 1e-6) << "mesh " << mesh;
    EXPECT_GT(drop_after(1.05 * critical, mesh), 10e-6) << "mesh " << mesh;
  }
}

std::string state_of(const Simulation& sim) {
  std::ostringstream bytes(std::ios::binary);
  BinaryWriter writer(bytes);
  sim.save_state(writer);
  return bytes.str();
}

// The factors are not in the state: a restored run draws them again from the ids, and goes on
// as the run that was saved. With a spread of zero the scattered law is the plain law bit for
// bit; with a spread, the same gas moves otherwise.
TEST(SurfaceEnergyScatter, ARestoredRunContinuesTheSameRun) {
  const auto gas = [](std::optional<double> cv) {
    Material m = scattered_material(cv.value_or(0.0));
    if (!cv) m.surface_energy_scatter = {};
    return Simulation(test::box_settings(m, 0.5e-3, true), test::random_gas(60, 0.5e-3, 3, 0.05),
                      {});
  };
  Simulation first = gas(1.0);
  first.run(3000);
  const std::string saved = state_of(first);
  first.run(3000);
  Simulation second = gas(1.0);
  std::istringstream in(saved, std::ios::binary);
  BinaryReader reader(in, "state.bin");
  second.restore_state(reader);
  second.run(3000);
  test::expect_same_particles(first.particles(), second.particles());

  Simulation uniform = gas(std::nullopt), unspread = gas(0.0);
  uniform.run(6000);
  unspread.run(6000);
  test::expect_same_particles(uniform.particles(), unspread.particles());
  EXPECT_NE(uniform.particles().position, first.particles().position);
}

}  // namespace
}  // namespace spreadsim::dem
