// Measured layers with known answers: a uniform slab, stripes of known period along each
// direction, a checkerboard of covered and bare squares, photon noise, clamped pixels, a region
// of interest, stacks, and inputs that do not fit together.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "scratch_folder.hpp"
#include "xray/layer_analysis.hpp"
#include "xray/simulated_exposures.hpp"
#include "xray/tiff_image.hpp"
#include "xray_test_support.hpp"

namespace spreadsim::xray {
namespace {

using test::PixelCentre;
constexpr double kMu = 2000.0;  // 1/m
constexpr double um = 1e-6;

XraySettings settings_110um() {
  XraySettings s;
  s.nominal_thickness_m = 110 * um;
  return s;
}

XrayLayer analyse(const Exposures& e, const XraySettings& s = settings_110um()) {
  return analyse_xray_layer(e, DepthConversion::beer_lambert(kMu), s);
}

// 200 x 100 pixels of 10 um: 2 mm x 1 mm, df 0.5 and 1 per mm, PSD rings 1 per mm wide.
constexpr std::size_t kWidth = 200, kHeight = 100;

TEST(XrayLayer, UniformSlabHasItsDepthEverywhere) {
  const auto layer = analyse(test::beer_lambert_exposures(
      kWidth, kHeight, [](PixelCentre) { return 50 * um; }, kMu));
  EXPECT_NEAR(layer.depth.statistics.mean, 50 * um, 1e-12);
  EXPECT_NEAR(layer.depth.statistics.mean_covered, 50 * um, 1e-12);
  EXPECT_DOUBLE_EQ(layer.depth.statistics.coverage, 1.0);
  EXPECT_LT(layer.depth.statistics.variance, 1e-24);
  EXPECT_NEAR(layer.packing_fraction_mean, 50.0 / 110.0, 1e-9);
  EXPECT_EQ(layer.counts.clamped(), 0u);
  EXPECT_NEAR(layer.counts.mean_unclamped, std::exp(-0.1), 1e-12);
  EXPECT_EQ(layer.effective_depth.nx, kWidth);
  EXPECT_EQ(layer.effective_depth.ny, kHeight);
}

double stripes(double s, double wavelength) {
  return 40 * um + 10 * um * std::sin(2.0 * std::numbers::pi * s / wavelength);
}

TEST(XrayLayer, StripesAlongTheSpreadingDirectionPeakAtTheirWavelength) {
  const auto layer = analyse(test::beer_lambert_exposures(
      kWidth, kHeight, [](PixelCentre p) { return stripes(p.x, 0.5e-3); }, kMu));
  EXPECT_NEAR(layer.depth.peak_wavelength_spreading_m, 0.5e-3, 1e-12);
  EXPECT_NEAR(layer.depth.peak_wavelength_total_m, 0.5e-3, 1e-12);
  EXPECT_TRUE(std::isnan(layer.depth.peak_wavelength_transverse_m));
  EXPECT_NEAR(layer.depth.statistics.variance, 50 * um * um, 1e-3 * 50 * um * um);  // a^2 / 2
  EXPECT_NEAR(layer.depth.statistics.mean, 40 * um, 1e-9 * um);
}

TEST(XrayLayer, StripesAlongTheTransverseDirectionPeakThere) {
  const auto layer = analyse(test::beer_lambert_exposures(
      kWidth, kHeight, [](PixelCentre p) { return stripes(p.y, 0.25e-3); }, kMu));
  EXPECT_NEAR(layer.depth.peak_wavelength_transverse_m, 0.25e-3, 1e-12);
  EXPECT_TRUE(std::isnan(layer.depth.peak_wavelength_spreading_m));
}

TEST(XrayLayer, SpreadingAlongImageYSwapsTheDirections) {
  XraySettings s = settings_110um();
  s.spreading_axis = SpreadingAxis::image_y;
  const auto layer =
      analyse(test::beer_lambert_exposures(
                  kWidth, kHeight, [](PixelCentre p) { return stripes(p.x, 0.5e-3); }, kMu),
              s);
  EXPECT_EQ(layer.effective_depth.nx, kHeight);  // x now runs down the image
  EXPECT_EQ(layer.effective_depth.ny, kWidth);
  EXPECT_NEAR(layer.depth.peak_wavelength_transverse_m, 0.5e-3, 1e-12);
  EXPECT_TRUE(std::isnan(layer.depth.peak_wavelength_spreading_m));
}

TEST(XrayLayer, CheckerboardOfCoveredAndBareSquares) {
  // 0.1 mm squares, 40 um deep or bare: period 0.2 mm along both axes, so the fundamental lies at
  // (5, 5) per mm, on the diagonal: ring 7, in neither +-15 deg sector.
  const auto depth = [](PixelCentre p) {
    const auto cell = [](double s) { return static_cast<long>(std::floor(s / 0.1e-3)); };
    return (cell(p.x) + cell(p.y)) % 2 == 0 ? 40 * um : 0.0;
  };
  const auto layer = analyse(test::beer_lambert_exposures(kWidth, kHeight, depth, kMu));
  const auto& st = layer.depth.statistics;
  EXPECT_DOUBLE_EQ(st.coverage, 0.5);
  EXPECT_NEAR(st.mean_covered, 40 * um, 1e-12);
  EXPECT_NEAR(st.mean, 20 * um, 1e-12);
  EXPECT_NEAR(st.variance, 400 * um * um, 1e-9 * um * um);
  EXPECT_DOUBLE_EQ(layer.depth.distribution.cumulative.front(), 0.5);  // the bare half
  EXPECT_NEAR(layer.depth.peak_wavelength_total_m, 1e-3 / 7.0, 1e-12);
  EXPECT_TRUE(std::isnan(layer.depth.peak_wavelength_spreading_m));
  EXPECT_TRUE(std::isnan(layer.depth.peak_wavelength_transverse_m));
  EXPECT_NEAR(layer.packing_fraction_mean, 20.0 / 110.0, 1e-9);
}

TEST(XrayLayer, PhotonNoiseSpreadsTheDepthAsPoissonStatisticsSay) {
  // 50 um slab, 10 000 bare counts: var(ln(P/B)) = 1/N_P + 1/N_B with N_P = 10 000 exp(-0.1).
  analysis::Map2D slab(kWidth, kHeight, 10 * um, 10 * um);
  for (double& v : slab.values) v = 50 * um;
  DetectorSettings detector;
  detector.bare_counts = 10000.0;
  detector.dark_counts = 200.0;
  detector.photon_noise = true;
  detector.seed = 7;
  const auto conversion = DepthConversion::beer_lambert(kMu);
  const auto images = simulate_exposures(slab, conversion, detector);
  const Exposures e{
      {"p", images.powder, 1}, {"b", images.bare, 1}, Frame{"d", images.dark, 1}, StackMode::mean};
  const auto layer = analyse_xray_layer(e, conversion, settings_110um());
  const double expected_std = std::sqrt(1.0 / (1e4 * std::exp(-0.1)) + 1.0 / 1e4) / kMu;  // 7.25 um
  EXPECT_NEAR(std::sqrt(layer.depth.statistics.variance), expected_std, 0.03 * expected_std);
  EXPECT_NEAR(layer.depth.statistics.mean, 50 * um, 0.2 * um);
  EXPECT_EQ(layer.counts.clamped(), 0u);  // 7 sigma from T = 1
}

TEST(XrayLayer, NoiseOnBarePlateClampsAboutHalfThePixelsAndSaysSo) {
  analysis::Map2D bare(kWidth, kHeight, 10 * um, 10 * um);
  DetectorSettings detector;
  detector.photon_noise = true;
  const auto conversion = DepthConversion::beer_lambert(kMu);
  const auto images = simulate_exposures(bare, conversion, detector);
  const Exposures e{{"p", images.powder, 1}, {"b", images.bare, 1}, std::nullopt, StackMode::mean};
  const auto layer = analyse_xray_layer(e, conversion, settings_110um());
  const double share =
      static_cast<double>(layer.counts.above_one) / static_cast<double>(layer.counts.pixels);
  EXPECT_NEAR(share, 0.5, 0.02);
  EXPECT_NEAR(layer.counts.mean_unclamped, 1.0, 1e-3);
  for (const double v : layer.transmission.values) ASSERT_LE(v, 1.0);
}

TEST(XrayLayer, PixelsOutsideZeroOneAreCountedAndClamped) {
  auto e = test::beer_lambert_exposures(
      10, 10, [](PixelCentre) { return 30 * um; }, kMu);
  e.powder.image.at(1, 1) = 20000.0;  // brighter than the bare plate: T > 1
  e.powder.image.at(2, 2) = 50.0;     // below the dark level: T < 0
  e.powder.image.at(3, 3) = 100.0;    // at the dark level: T = 0
  e.bare.image.at(4, 4) = 100.0;      // a bare pixel at the dark level: no reference
  const auto layer = analyse(e);
  EXPECT_EQ(layer.counts.pixels, 100u);
  EXPECT_EQ(layer.counts.above_one, 1u);
  EXPECT_EQ(layer.counts.not_positive, 2u);
  EXPECT_EQ(layer.counts.no_reference, 1u);
  EXPECT_EQ(layer.counts.clamped(), 4u);
  // Image row r is map row 9 - r.
  EXPECT_EQ(layer.effective_depth.at(1, 8), 0.0);
  EXPECT_NEAR(layer.effective_depth.at(2, 7), -std::log(1e-3) / kMu, 1e-12);
  EXPECT_EQ(layer.effective_depth.at(4, 5), 0.0);
  EXPECT_NEAR(layer.effective_depth.at(5, 5), 30 * um, 1e-12);
}

TEST(XrayLayer, RegionOfInterestKeepsOnlyItsPixels) {
  // Left 100 columns 20 um, right 100 columns 60 um; the region takes 60 columns of the right.
  auto e = test::beer_lambert_exposures(
      kWidth, kHeight, [](PixelCentre p) { return p.x < 1e-3 ? 20 * um : 60 * um; }, kMu);
  XraySettings s = settings_110um();
  s.region = PixelRegion{120, 10, 180, 90};
  const auto layer = analyse(e, s);
  EXPECT_EQ(layer.effective_depth.nx, 60u);
  EXPECT_EQ(layer.effective_depth.ny, 80u);
  EXPECT_EQ(layer.counts.pixels, 4800u);
  EXPECT_NEAR(layer.depth.statistics.mean, 60 * um, 1e-12);
  s.region = PixelRegion{120, 10, 201, 90};
  EXPECT_THROW(analyse(e, s), Error);
}

class XrayLayerFiles : public test::ScratchFolderTest {};

TEST_F(XrayLayerFiles, SummedAndAveragedStacksGiveTheSameTransmission) {
  const auto e = test::beer_lambert_exposures(
      20, 10, [](PixelCentre) { return 40 * um; }, kMu, 10000.0, 100.0);
  // Two frames of 0.9 and 1.1 times the signal above dark average to the true frame.
  const auto frames = [&](const Image& image) {
    Image low = image, high = image;
    for (std::size_t i = 0; i < image.size(); ++i) {
      low.values[i] = 100.0 + 0.9 * (image.values[i] - 100.0);
      high.values[i] = 100.0 + 1.1 * (image.values[i] - 100.0);
    }
    return std::vector<Image>{low, high};
  };
  write_tiff(dir_ / "powder.tif", frames(e.powder.image));
  write_tiff(dir_ / "bare.tif", frames(e.bare.image));
  write_tiff(dir_ / "dark.tif", {e.dark->image, e.dark->image});
  for (const StackMode mode : {StackMode::mean, StackMode::sum}) {
    const auto loaded =
        load_exposures(dir_ / "powder.tif", dir_ / "bare.tif", dir_ / "dark.tif", mode);
    const auto layer = analyse(loaded);
    EXPECT_NEAR(layer.depth.statistics.mean, 40 * um, 1e-4 * um);  // float32 pages
  }
  write_tiff(dir_ / "bare1.tif", {e.bare.image});
  EXPECT_THROW(
      load_exposures(dir_ / "powder.tif", dir_ / "bare1.tif", std::nullopt, StackMode::sum), Error);
}

TEST_F(XrayLayerFiles, MismatchedSizesNameBothFiles) {
  write_tiff(dir_ / "powder.tif", {Image(20, 10, 5000.0)}, {TiffSampleFormat::uint16});
  write_tiff(dir_ / "bare.tif", {Image(20, 11, 9000.0)}, {TiffSampleFormat::uint16});
  try {
    load_exposures(dir_ / "powder.tif", dir_ / "bare.tif", std::nullopt, StackMode::mean);
    FAIL() << "no error";
  } catch (const Error& error) {
    const std::string m = error.what();
    EXPECT_NE(m.find((dir_ / "bare.tif").string() + ": image is 20 x 11 pixels"), std::string::npos)
        << m;
    EXPECT_NE(m.find((dir_ / "powder.tif").string() + " is 20 x 10"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace spreadsim::xray
