// Conservation laws: energy for elastic frictionless gases, linear momentum for any law in a
// periodic box, angular momentum (orbital plus spin) for frictional adhesive clusters; each with
// the linear law and with Hertz-Mindlin, on every backend (backend_cases.hpp).
#include <gtest/gtest.h>

#include "backend_cases.hpp"
#include "test_support.hpp"

namespace spreadsim::dem {
namespace {

constexpr double size = 0.4e-3;

// The law under test: the reference study's linear law, or Hertz-Mindlin with E = 1 MPa (its
// default step close to the linear one, so that the same steps see as many collisions).
template <typename Case>
class Conservation : public ::testing::Test {
 protected:
  using Simulation = BasicSimulation<typename Case::Backend>;
  static Material with_law(Material m) {
    if (Case::model == NormalModel::hertz) {
      m.normal_model = NormalModel::hertz;
      m.tangential_model = TangentialModel::mindlin;
      m.youngs_modulus_pa = 1e6;
    }
    return m;
  }
};
TYPED_TEST_SUITE(Conservation, test::BackendsWithLaws, test::BackendNames);

TYPED_TEST(Conservation, ElasticFrictionlessGasConservesEnergy) {
  const Material m = TestFixture::with_law(test::plain_material(1.0));
  typename TestFixture::Simulation sim(test::box_settings(m, size, true),
                                       test::random_gas(150, size, 7, 0.2), {});
  const double e0 = sim.particles().kinetic_energy() + sim.elastic_energy();
  double worst = 0.0;
  std::size_t contacts_seen = 0;
  for (int block = 0; block < 40; ++block) {
    sim.run(100);
    contacts_seen += sim.touching_pairs();
    const double e = sim.particles().kinetic_energy() + sim.elastic_energy();
    worst = std::max(worst, std::abs(e - e0) / e0);
  }
  EXPECT_GT(contacts_seen, 0u);
  EXPECT_LT(worst, 2e-3);
  EXPECT_NEAR(sim.particles().rotational_energy(), 0.0, 1e-30);  // frictionless: no spin
}

TYPED_TEST(Conservation, DissipativeCohesiveGasConservesLinearMomentum) {
  const Material m = TestFixture::with_law(Material{});  // friction, rolling, adhesion, e = 0.4
  typename TestFixture::Simulation sim(test::box_settings(m, size, true),
                                       test::random_gas(150, size, 11, 0.2), {});
  const Vec3 p0 = sim.particles().linear_momentum();
  const double e0 = sim.particles().kinetic_energy();
  sim.run(4000);
  const Vec3 p1 = sim.particles().linear_momentum();
  const double scale = 150 * test::sphere_mass(15e-6) * 0.2;
  EXPECT_NEAR(p1.x, p0.x, 1e-12 * scale);
  EXPECT_NEAR(p1.y, p0.y, 1e-12 * scale);
  EXPECT_NEAR(p1.z, p0.z, 1e-12 * scale);
  EXPECT_LT(sim.particles().kinetic_energy(), 0.9 * e0);  // collisions happened and dissipated
}

Vec3 angular_momentum(const ParticleStore& p) {
  Vec3 total;
  for (std::size_t i = 0; i < p.size(); ++i)
    total += p.mass[i] * cross(p.position[i], p.velocity[i]) +
             (1.0 / p.inverse_inertia[i]) * p.angular_velocity[i];
  return total;
}

TYPED_TEST(Conservation, FrictionalClusterConservesAngularMomentum) {
  Material m = TestFixture::with_law(Material{});
  m.friction = 0.5;
  // An open box, no walls, no gravity: nothing exerts an external torque.
  typename TestFixture::Simulation sim(test::box_settings(m, size, false),
                                       test::random_gas(120, size, 3, 0.2, 100e-6), {});
  const Vec3 l0 = angular_momentum(sim.particles());
  sim.run(4000);
  const Vec3 l1 = angular_momentum(sim.particles());
  EXPECT_GT(sim.particles().rotational_energy(), 0.0);
  const double scale = 120 * test::sphere_mass(15e-6) * 0.2 * size;
  EXPECT_NEAR(l1.x, l0.x, 1e-10 * scale);
  EXPECT_NEAR(l1.y, l0.y, 1e-10 * scale);
  EXPECT_NEAR(l1.z, l0.z, 1e-10 * scale);
}

}  // namespace
}  // namespace spreadsim::dem
