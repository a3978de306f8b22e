// Packing-fraction field and simulated X-ray maps against known packings and exact geometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analysis/effective_depth.hpp"
#include "analysis/packing_field.hpp"
#include "core/error.hpp"

namespace spreadsim::analysis {
namespace {

constexpr double pi = std::numbers::pi;

// Simple cubic stacking of equal touching spheres of diameter d, `layers` high, resting on z = 0.
std::vector<Sphere> simple_cubic(double d, std::size_t nx, std::size_t ny, std::size_t layers,
                                 double x_offset = 0.0) {
  std::vector<Sphere> s;
  for (std::size_t k = 0; k < layers; ++k)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i)
        s.push_back({{x_offset + (i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d}, 0.5 * d});
  return s;
}

TEST(PackingField, SimpleCubicMonolayerHasPiOverSixAtHeightD) {
  const double d = 25e-6;  // 4 x 4 spheres per 100 um bin
  const LayerWindow w{0, 1e-3, 0, 0.5e-3, 0.0, 0.0};
  const auto lattice = simple_cubic(d, 40, 20, 1);
  const PackingField f = compute_packing_field(lattice, w, {100e-6, 0.5e-6});
  EXPECT_EQ(f.packing_fraction.nx, 10u);
  EXPECT_EQ(f.packing_fraction.ny, 5u);
  EXPECT_NEAR(f.mean_layer_height_m, d, 1e-15);
  EXPECT_NEAR(f.mean, pi / 6, 3e-3);  // 50 voxels per diameter
  EXPECT_LT(f.std, 1e-6);             // every bin holds the same 16 spheres
  // The study's 2.5 um voxels (10 per diameter here) overestimate by about 5 %: the reason the
  // voxel size is a setting and its convergence is tested below.
  EXPECT_NEAR(compute_packing_field(lattice, w).mean, pi / 6, 0.06 * pi / 6);
}

TEST(PackingField, StackedSimpleCubicKeepsPiOverSixAndTheRightHeight) {
  const double d = 20e-6;
  const LayerWindow w{0, 0.4e-3, 0, 0.2e-3, 0.0, 0.0};
  const PackingField f = compute_packing_field(simple_cubic(d, 20, 10, 4), w, {100e-6, 0.5e-6});
  EXPECT_NEAR(f.mean_layer_height_m, 4 * d, 1e-15);
  EXPECT_NEAR(f.mean, pi / 6, 3e-3);
}

TEST(PackingField, VoxelRefinementConvergesToPiOverSix) {
  const double d = 25e-6;
  const LayerWindow w{0, 0.2e-3, 0, 0.2e-3, 0.0, 0.0};
  const auto spheres = simple_cubic(d, 8, 8, 1);
  double previous_error = 1.0;
  for (const double voxel : {5e-6, 2.5e-6, 1.25e-6, 0.625e-6}) {
    const double error = std::abs(compute_packing_field(spheres, w, {100e-6, voxel}).mean - pi / 6);
    EXPECT_LT(error, previous_error * 0.9 + 1e-4) << "voxel " << voxel;
    previous_error = error;
  }
  EXPECT_LT(previous_error, 2e-3);
}

TEST(PackingField, HalfFilledWindowHalvesMeanHeightAndPacking) {
  const double d = 25e-6;
  // Spheres only over x in [0, 0.5 mm) of a 1 mm window.
  const LayerWindow w{0, 1e-3, 0, 0.5e-3, 0.0, 0.0};
  const PackingField f = compute_packing_field(simple_cubic(d, 20, 20, 1), w, {100e-6, 0.5e-6});
  EXPECT_NEAR(f.mean_layer_height_m, 0.5 * d, 1e-15);
  // Below h = d/2 the filled bins hold the lower hemispheres: pi/6 of the column again.
  for (std::size_t iy = 0; iy < f.packing_fraction.ny; ++iy) {
    EXPECT_NEAR(f.packing_fraction.at(0, iy), pi / 6, 5e-3);
    EXPECT_EQ(f.packing_fraction.at(9, iy), 0.0);
    EXPECT_EQ(f.bin_height.at(9, iy), 0.0);
  }
  EXPECT_NEAR(f.mean, pi / 12, 3e-3);
  EXPECT_NEAR(f.std, pi / 12, 3e-3);
  EXPECT_EQ(f.min, 0.0);
}

TEST(PackingField, SpheresCrossingThePeriodicWidthCountOnBothSides) {
  const double r = 40e-6, width = 0.2e-3;
  const LayerWindow w{0, 0.2e-3, 0, width, 0.0, width};
  const std::vector<Sphere> one{{{0.1e-3, 0.0, r}, r}};  // centred on the seam y = 0 = W
  const PackingField f = compute_packing_field(one, w, {100e-6, 1e-6});
  double volume = 0.0;
  for (const double v : f.packing_fraction.values)
    volume +=
        v * f.packing_fraction.pixel_x_m * f.packing_fraction.pixel_y_m * f.mean_layer_height_m;
  // Mean height: one of the four bins is 2r high, so h = r/2; the sphere volume below r/2.
  const double h = 0.5 * r;
  const double cap = pi * h * h * (3 * r - h) / 3;  // spherical cap of height h
  EXPECT_NEAR(f.mean_layer_height_m, h, 1e-15);
  EXPECT_NEAR(volume, cap, 0.02 * cap);
  EXPECT_GT(f.packing_fraction.at(0, 0), 0.0);
  EXPECT_NEAR(f.packing_fraction.at(0, 0), f.packing_fraction.at(0, 1),
              0.02 * f.packing_fraction.at(0, 0));
}

TEST(PackingField, RejectsAnInvertedWindow) {
  EXPECT_THROW(compute_packing_field({}, {1e-3, 0, 0, 1e-3, 0, 0}), Error);
}

TEST(EffectiveDepth, SingleSphereHasTheExactChordProfileAndVolume) {
  const double r = 50e-6;
  const LayerWindow w{0, 0.2e-3, 0, 0.2e-3, 0.0, 0.0};
  const Map2D depth = effective_depth_map({{{0.1e-3, 0.1e-3, r}, r}}, w, 2e-6);
  double volume = 0.0;
  for (std::size_t iy = 0; iy < depth.ny; ++iy)
    for (std::size_t ix = 0; ix < depth.nx; ++ix) {
      const double rho2 =
          std::pow(depth.centre_x(ix) - 0.1e-3, 2) + std::pow(depth.centre_y(iy) - 0.1e-3, 2);
      const double chord = rho2 < r * r ? 2 * std::sqrt(r * r - rho2) : 0.0;
      ASSERT_NEAR(depth.at(ix, iy), chord, 1e-15);
      volume += depth.at(ix, iy) * depth.pixel_x_m * depth.pixel_y_m;
    }
  const double exact = 4.0 / 3.0 * pi * r * r * r;
  EXPECT_NEAR(volume, exact, 1e-3 * exact);
  const Map2D top = top_surface_map({{{0.1e-3, 0.1e-3, r}, r}}, w, 2e-6);
  // The nearest pixel centres sit 1 um off the sphere's axis in x and in y.
  const double highest = r + std::sqrt(r * r - 2e-12);
  EXPECT_NEAR(*std::max_element(top.values.begin(), top.values.end()), highest, 1e-15);
}

TEST(EffectiveDepth, SimpleCubicDepthAveragesToPiOverSixOfTheHeight) {
  const double d = 25e-6;
  const LayerWindow w{0, 0.5e-3, 0, 0.5e-3, 0.0, 0.0};
  const Map2D depth = effective_depth_map(simple_cubic(d, 20, 20, 2), w, 1e-6);
  double mean = 0.0;
  for (const double v : depth.values) mean += v;
  mean /= static_cast<double>(depth.size());
  EXPECT_NEAR(mean / (2 * d), pi / 6, 2e-3);
  const Map2D packing = packing_map(depth, 2 * d);
  EXPECT_NEAR(packing.at(12, 12), depth.at(12, 12) / (2 * d), 1e-15);
}

}  // namespace
}  // namespace spreadsim::analysis
