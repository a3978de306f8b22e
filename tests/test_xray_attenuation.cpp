// From transmission to effective depth: the mixture rule over the reference tables, log-log
// interpolation in energy, Beer-Lambert and calibration curves, and their input errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "core/error.hpp"
#include "scratch_folder.hpp"
#include "xray/attenuation.hpp"
#include "xray/depth_conversion.hpp"

namespace spreadsim::xray {
namespace {

class XrayAttenuation : public test::ScratchFolderTest {};

void expect_error_containing(const std::function<void()>& action, const std::string& text) {
  try {
    action();
    ADD_FAILURE() << "no error, expected one containing '" << text << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST_F(XrayAttenuation, MixtureRuleReproducesTheTablesTi6Al4VColumn) {
  // The reference table's alloy column is 0.90 Ti + 0.06 Al + 0.04 V, rounded to 4 digits.
  const auto table = read_mass_attenuation_table(default_attenuation_csv());
  const auto alloy = read_composition(write("ti6al4v.csv", "element,wt_pct\nTi,90\nAl,6\nV,4\n"));
  for (const double energy : table.energy_kev) {
    const auto mix = mixture_mass_attenuation(table, alloy, energy);
    EXPECT_NEAR(mix.cm2_g, mass_attenuation_cm2_g(table, "ti6al4v", energy), 1e-3 * mix.cm2_g)
        << energy << " keV";
    EXPECT_EQ(mix.unmodelled_mass_fraction, 0.0);
  }
}

TEST_F(XrayAttenuation, StudyPowderCompositionWithBalanceAndUnlistedImpurities) {
  const auto table = read_mass_attenuation_table(default_attenuation_csv());
  const auto powder = read_composition(default_composition_csv());
  double total = 0.0, ti = 0.0;
  for (const auto& e : powder.entries) {
    total += e.mass_fraction;
    if (e.element == "Ti") ti = e.mass_fraction;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_NEAR(ti, 0.89025, 1e-12);  // 100 - 10.975 wt%
  const auto mix = mixture_mass_attenuation(table, powder, 30.0);
  EXPECT_NEAR(mix.unmodelled_mass_fraction, 0.00615, 1e-12);  // C O N H Fe other
  EXPECT_EQ(mix.unmodelled_elements, (std::vector<std::string>{"C", "O", "N", "H", "Fe", "other"}));
  // (0.89025 * 4.972 + 0.0636 * 1.128 + 0.04 * 5.564) / 0.99385 at 30 keV, a table energy.
  EXPECT_NEAR(mix.cm2_g, 4.74983529, 1e-8);
  EXPECT_NEAR(attenuation_per_m(mix.cm2_g, 4430.0), 2104.17703, 1e-5);  // 1 / mm: 2.104
}

TEST_F(XrayAttenuation, InterpolatesLogLogBetweenEnergies) {
  // mu/rho = 1000 E^-3 is a straight line in log-log, so interpolation is exact anywhere.
  const auto table = read_mass_attenuation_table(
      write("power.csv", "# a power law\nenergy_kev,fe\n10,1\n40,0.015625\n"));
  EXPECT_NEAR(mass_attenuation_cm2_g(table, "Fe", 20.0), 0.125, 1e-12);
  EXPECT_NEAR(mass_attenuation_cm2_g(table, "fe", 25.0), 1000.0 / 15625.0, 1e-12);
  expect_error_containing([&] { mass_attenuation_cm2_g(table, "fe", 50.0); }, "outside the table");
  expect_error_containing([&] { mass_attenuation_cm2_g(table, "cu", 20.0); }, "no column for 'cu'");
}

TEST_F(XrayAttenuation, UnitsOfTheLinearCoefficient) {
  EXPECT_DOUBLE_EQ(attenuation_per_m(1.0, 1000.0), 100.0);  // 1 cm^2/g at 1 g/cm^3 is 1 / cm
}

TEST_F(XrayAttenuation, BadTablesAndCompositionsNameFileAndLine) {
  const auto decreasing = write("e.csv", "energy_kev,ti\n20,1\n10,2\n");
  expect_error_containing([&] { read_mass_attenuation_table(decreasing); },
                          decreasing.string() + ":3");
  const auto word = write("w.csv", "energy_kev,ti\n10,1\n20,lots\n");
  expect_error_containing([&] { read_mass_attenuation_table(word); },
                          "'lots' is not a finite number");
  const auto short_sum = write("c.csv", "element,wt_pct\nTi,80\nAl,6\n");
  expect_error_containing([&] { read_composition(short_sum); }, "sum to 86");
  const auto two = write("b.csv", "element,wt_pct\nTi,balance\nAl,balance\n");
  expect_error_containing([&] { read_composition(two); }, two.string() + ":3: a second 'balance'");
}

TEST_F(XrayAttenuation, BeerLambertBothWays) {
  const auto c = DepthConversion::beer_lambert(2000.0);
  EXPECT_NEAR(c.depth_m(std::exp(-0.2)), 100e-6, 1e-15);
  EXPECT_NEAR(c.transmission(100e-6), std::exp(-0.2), 1e-15);
  EXPECT_EQ(c.depth_m(1.0), 0.0);
  EXPECT_FALSE(c.extrapolated(1e-9));
}

TEST_F(XrayAttenuation, CalibrationCurveIsLinearInOpticalDepth) {
  // A hardening beam: 50 um transmit 0.8, 200 um transmit 0.5 (mu falls with depth).
  const auto c = DepthConversion::calibration(
      read_calibration(write("cal.csv", "transmission,effective_depth_um\n0.5,200\n0.8,50\n")),
      "cal.csv");
  // -ln T halfway between the nodes: T = sqrt(0.8 * 0.5), depth halfway.
  EXPECT_NEAR(c.depth_m(std::sqrt(0.4)), 125e-6, 1e-12);
  // Between T = 1 (depth 0) and the first node the implicit origin applies.
  EXPECT_NEAR(c.depth_m(std::sqrt(0.8)), 25e-6, 1e-12);
  // Past the deepest node: the last segment continued, and flagged.
  const double t =
      std::exp(2.0 * std::log(0.5) - std::log(0.8));  // one more segment's optical depth
  EXPECT_NEAR(c.depth_m(t), 350e-6, 1e-12);
  EXPECT_TRUE(c.extrapolated(t));
  EXPECT_FALSE(c.extrapolated(0.6));
  for (const double depth : {0.0, 10e-6, 125e-6, 400e-6})
    EXPECT_NEAR(c.depth_m(c.transmission(depth)), depth, 1e-12);
}

TEST_F(XrayAttenuation, CalibrationMatchesBeerLambertForAMonochromaticBeam) {
  const auto b = DepthConversion::beer_lambert(2104.0);
  std::vector<CalibrationPoint> foils;
  for (const double um : {20.0, 60.0, 150.0})
    foils.push_back({b.transmission(um * 1e-6), um * 1e-6});
  const auto c = DepthConversion::calibration(foils, "foils");
  for (const double t : {0.99, 0.9, 0.75, 0.5, 0.3})
    EXPECT_NEAR(c.depth_m(t), b.depth_m(t), 1e-12) << t;
}

TEST_F(XrayAttenuation, BadCalibrationCurvesAreErrors) {
  const auto outside = write("o.csv", "transmission,effective_depth_um\n1.2,10\n");
  expect_error_containing([&] { read_calibration(outside); },
                          outside.string() + ":2: transmission");
  expect_error_containing(
      [] {
        DepthConversion::calibration({{0.8, 50e-6}, {0.5, 40e-6}}, "folded");
      },
      "folded: effective depth must grow strictly");
  expect_error_containing(
      [] {
        DepthConversion::calibration({{1.0, 0.0}}, "flat");
      },
      "needs a point with transmission below 1");
}

}  // namespace
}  // namespace spreadsim::xray
