#include "analysis/map_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <thread>

namespace sa = spreadsim::analysis;

namespace {

sa::Map2D random_map(std::size_t nx, std::size_t ny, double px, double py, unsigned seed) {
  sa::Map2D m(nx, ny, px, py);
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(30e-6, 8e-6);  // offset like a layer depth
  for (double& v : m.values) v = g(rng);
  return m;
}

double variance(const std::vector<double>& v) {
  double mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double s = 0.0;
  for (double x : v) s += (x - mean) * (x - mean);
  return s / static_cast<double>(v.size());
}

// The windowed, mean-subtracted field, written out independently of the implementation.
std::vector<double> hann_windowed(const sa::Map2D& m) {
  const auto w = [](std::size_t i, std::size_t n) {
    return 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * (i + 0.5) / static_cast<double>(n)));
  };
  double mean = 0.0, ms = 0.0;
  for (double x : m.values) mean += x;
  mean /= static_cast<double>(m.size());
  std::vector<double> g(m.size());
  for (std::size_t iy = 0; iy < m.ny; ++iy)
    for (std::size_t ix = 0; ix < m.nx; ++ix) {
      const double wi = w(ix, m.nx) * w(iy, m.ny);
      g[iy * m.nx + ix] = (m.at(ix, iy) - mean) * wi;
      ms += wi * wi;
    }
  ms /= static_cast<double>(m.size());
  for (double& x : g) x /= std::sqrt(ms);
  return g;
}

// 5 mm x 1 mm at 10 um: df_x = 200 /m, df_y = 1000 /m, ring width 1000 /m.
sa::Map2D sinusoid(bool along_x, double wavelength) {
  sa::Map2D m(500, 100, 10e-6, 10e-6);
  for (std::size_t iy = 0; iy < m.ny; ++iy)
    for (std::size_t ix = 0; ix < m.nx; ++ix) {
      const double s = along_x ? m.centre_x(ix) : m.centre_y(iy);
      m.at(ix, iy) = 40e-6 + 5e-6 * std::sin(2.0 * std::numbers::pi * s / wavelength);
    }
  return m;
}

double sum(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s;
}

struct Size {
  std::size_t nx, ny;
  double px, py;
};
const Size kSizes[] = {{64, 32, 10e-6, 10e-6}, {63, 17, 10e-6, 25e-6}, {50, 51, 7e-6, 3e-6},
                       {1, 9, 5e-6, 5e-6},     {128, 1, 5e-6, 2e-6},   {33, 40, 12e-6, 4e-6}};

}  // namespace

TEST(MapStatistics, CoverageOfCheckerboard) {
  sa::Map2D m(20, 16, 10e-6, 10e-6);
  for (std::size_t iy = 0; iy < m.ny; ++iy)
    for (std::size_t ix = 0; ix < m.nx; ++ix) m.at(ix, iy) = (ix + iy) % 2 ? 50e-6 : 0.0;
  const auto s = sa::coverage_statistics(m, 10e-6);
  EXPECT_DOUBLE_EQ(s.coverage, 0.5);
  EXPECT_NEAR(s.mean_covered, 50e-6, 1e-12 * 50e-6);  // summation rounding only
  EXPECT_NEAR(s.mean, 25e-6, 1e-12 * 25e-6);
  EXPECT_NEAR(s.variance, 25e-6 * 25e-6, 1e-12 * 25e-6 * 25e-6);
}

TEST(MapStatistics, CoverageOfEmptyLayerIsZero) {
  sa::Map2D m(8, 8, 10e-6, 10e-6);
  const auto s = sa::coverage_statistics(m, 10e-6);
  EXPECT_EQ(s.coverage, 0.0);
  EXPECT_EQ(s.mean_covered, 0.0);
  EXPECT_EQ(s.variance, 0.0);
}

TEST(MapStatistics, CdfOfLinearRampIsLinear) {
  sa::Map2D m(250, 4, 10e-6, 10e-6);
  for (std::size_t i = 0; i < m.size(); ++i) m.values[i] = 1e-6 * (static_cast<double>(i) + 0.5);
  const std::size_t bins = 20;
  const auto d = sa::value_distribution(m, bins);
  ASSERT_EQ(d.cumulative.size(), bins);
  ASSERT_EQ(d.upper_edge.size(), bins);
  EXPECT_DOUBLE_EQ(d.cumulative.back(), 1.0);
  EXPECT_DOUBLE_EQ(d.upper_edge.back(), 999.5e-6);
  for (std::size_t b = 0; b < bins; ++b) {
    EXPECT_NEAR(d.cumulative[b], (b + 1.0) / bins, 1.0 / m.size() + 1e-12) << b;
    EXPECT_NEAR(static_cast<double>(d.count[b]), 50.0, 1.0) << b;
  }
}

TEST(MapStatistics, CdfCountsValuesOnAnEdgeAsBelowIt) {
  sa::Map2D m(5, 1, 1e-5, 1e-5);
  m.values = {0.0, 1.0, 2.0, 3.0, 4.0};  // every value but the minimum sits on an upper edge
  const auto d = sa::value_distribution(m, 4);
  const std::vector<double> expected = {0.4, 0.6, 0.8, 1.0};  // share <= 1, 2, 3, 4
  ASSERT_EQ(d.cumulative.size(), 4u);
  for (std::size_t b = 0; b < 4; ++b) {
    EXPECT_DOUBLE_EQ(d.upper_edge[b], b + 1.0);
    EXPECT_DOUBLE_EQ(d.cumulative[b], expected[b]) << b;
  }
}

TEST(MapStatistics, DistributionOfConstantMapHasOneBin) {
  sa::Map2D m(5, 5, 1e-5, 1e-5);
  for (double& v : m.values) v = 3e-5;
  const auto d = sa::value_distribution(m, 10);
  ASSERT_EQ(d.count.size(), 1u);
  EXPECT_EQ(d.count[0], 25u);
  EXPECT_DOUBLE_EQ(d.upper_edge[0], 3e-5);
  EXPECT_DOUBLE_EQ(d.cumulative[0], 1.0);
}

TEST(MapStatistics, ParsevalWithoutWindow) {
  unsigned seed = 1;
  for (const auto& z : kSizes) {
    const auto m = random_map(z.nx, z.ny, z.px, z.py, seed++);
    const auto ps = sa::power_spectrum(m, false);
    ASSERT_EQ(ps.power.size(), z.nx * z.ny);
    const double var = variance(m.values);
    EXPECT_NEAR(ps.total(), var, 1e-12 * var) << z.nx << "x" << z.ny;
  }
}

TEST(MapStatistics, ParsevalWithHannWindow) {
  unsigned seed = 100;
  for (const auto& z : kSizes) {
    if (z.nx == 1 || z.ny == 1) continue;  // a 1-sample Hann window is degenerate
    const auto m = random_map(z.nx, z.ny, z.px, z.py, seed++);
    const auto ps = sa::power_spectrum(m, true);
    const double var = variance(hann_windowed(m));
    EXPECT_NEAR(ps.total(), var, 1e-12 * var) << z.nx << "x" << z.ny;
    EXPECT_GT(std::abs(ps.total() - variance(m.values)), 1e-6 * var);  // the window did act
  }
}

TEST(MapStatistics, HannPreservesPowerOfWhiteNoiseOnAverage) {
  const auto m = random_map(256, 256, 10e-6, 10e-6, 7);
  const double raw = variance(m.values);
  EXPECT_NEAR(sa::power_spectrum(m, true).total(), raw, 0.05 * raw);
}

TEST(MapStatistics, SpectrumIsHermitianAndFrequenciesSigned) {
  const auto m = random_map(7, 6, 10e-6, 20e-6, 3);
  const auto ps = sa::power_spectrum(m);
  EXPECT_DOUBLE_EQ(ps.df_x, 1.0 / 70e-6);
  EXPECT_DOUBLE_EQ(ps.df_y, 1.0 / 120e-6);
  EXPECT_DOUBLE_EQ(ps.frequency_x(3), 3 * ps.df_x);
  EXPECT_DOUBLE_EQ(ps.frequency_x(4), -3 * ps.df_x);
  EXPECT_DOUBLE_EQ(ps.frequency_y(3), 3 * ps.df_y);
  EXPECT_DOUBLE_EQ(ps.frequency_y(5), -1 * ps.df_y);
  for (std::size_t ky = 0; ky < 6; ++ky)
    for (std::size_t kx = 0; kx < 7; ++kx)
      EXPECT_NEAR(ps.power[ky * 7 + kx], ps.power[((6 - ky) % 6) * 7 + (7 - kx) % 7], 1e-25);
}

TEST(MapStatistics, ConstantMapHasZeroPower) {
  sa::Map2D m(30, 20, 10e-6, 10e-6);
  for (double& v : m.values) v = 0.1;  // not exactly representable: the mean carries rounding
  const auto ps = sa::power_spectrum(m, false);
  EXPECT_EQ(ps.total(), 0.0);
  EXPECT_LT(sa::power_spectrum(m, true).total(), 1e-28);
  const auto r = sa::radial_spectrum(ps);
  EXPECT_TRUE(std::isnan(sa::peak_wavelength(r, r.total, 0.0, 1e9)));
}

TEST(MapStatistics, RadialDensityIntegratesToVariance) {
  unsigned seed = 200;
  for (const auto& z : kSizes) {
    const auto m = random_map(z.nx, z.ny, z.px, z.py, seed++);
    const auto ps = sa::power_spectrum(m);
    const auto r = sa::radial_spectrum(ps);
    EXPECT_DOUBLE_EQ(r.df, std::max(ps.df_x, ps.df_y));
    ASSERT_FALSE(r.frequency.empty());
    EXPECT_DOUBLE_EQ(r.frequency.back(), (r.frequency.size() - 1.0) * r.df);
    // Ring 0 (|f| < df/2) holds only DC, zeroed, when df_x and df_y are within a factor 2.
    if (std::max(ps.df_x, ps.df_y) < 2.0 * std::min(ps.df_x, ps.df_y)) {
      EXPECT_EQ(r.total[0], 0.0);
    }
    const double var = variance(m.values);
    EXPECT_NEAR(sum(r.total) * r.df, var, 1e-12 * var) << z.nx << "x" << z.ny;
    EXPECT_LE(sum(r.spreading) * r.df, var * (1 + 1e-12));
    EXPECT_LE(sum(r.transverse) * r.df, var * (1 + 1e-12));
  }
}

TEST(MapStatistics, SinusoidAlongXPeaksInSpreadingSector) {
  const auto m = sinusoid(true, 0.5e-3);
  const auto r = sa::radial_spectrum(sa::power_spectrum(m), 15.0);
  const double lambda = sa::peak_wavelength(r, r.spreading, 1e3, 1e4);
  EXPECT_NEAR(1.0 / lambda, 1.0 / 0.5e-3, r.df);
  EXPECT_NEAR(lambda, 0.5e-3, 1e-12);
  const double total = sum(r.total);
  EXPECT_NEAR(sum(r.spreading), total, 1e-9 * total);
  EXPECT_LT(sum(r.transverse), 1e-6 * total);
  EXPECT_TRUE(std::isnan(sa::peak_wavelength(r, r.transverse, 1e3, 1e4)));
}

TEST(MapStatistics, SinusoidAlongYPeaksInTransverseSector) {
  const auto m = sinusoid(false, 0.25e-3);
  const auto r = sa::radial_spectrum(sa::power_spectrum(m), 15.0);
  const double lambda = sa::peak_wavelength(r, r.transverse, 1e3, 1e4);
  EXPECT_NEAR(1.0 / lambda, 1.0 / 0.25e-3, r.df);
  const double total = sum(r.total);
  EXPECT_NEAR(sum(r.transverse), total, 1e-9 * total);
  EXPECT_LT(sum(r.spreading), 1e-6 * total);
  // Variance of A sin is A^2 / 2.
  EXPECT_NEAR(total * r.df, 0.5 * 5e-6 * 5e-6, 1e-12 * 5e-6 * 5e-6);
}

TEST(MapStatistics, PeakWavelengthRespectsBand) {
  sa::RadialSpectrum r;
  r.df = 1000.0;
  r.frequency = {0.0, 1000.0, 2000.0, 3000.0};
  const std::vector<double> d = {0.0, 5.0, 1.0, 3.0};
  EXPECT_DOUBLE_EQ(sa::peak_wavelength(r, d, 0.0, 1e9), 1e-3);
  EXPECT_DOUBLE_EQ(sa::peak_wavelength(r, d, 1500.0, 1e9), 1.0 / 3000.0);
  EXPECT_TRUE(std::isnan(sa::peak_wavelength(r, d, 3500.0, 1e9)));
}

TEST(MapStatistics, ConcurrentSpectraAgree) {
  const auto m = random_map(48, 40, 10e-6, 10e-6, 11);
  const double expected = sa::power_spectrum(m, true).total();
  std::vector<double> got(8);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < got.size(); ++t)
    threads.emplace_back([&, t] { got[t] = sa::power_spectrum(m, t % 2 == 0).total(); });
  for (auto& th : threads) th.join();
  const double raw = sa::power_spectrum(m, false).total();
  for (std::size_t t = 0; t < got.size(); ++t)
    EXPECT_DOUBLE_EQ(got[t], t % 2 == 0 ? expected : raw);
}
