// From transmission to effective depth: the mixture rule over the reference tables, log-log
// interpolation in energy, Beer-Lambert, calibration curves and polychromatic beams (spectra,
// filters, detectors), and their input errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "core/error.hpp"
#include "scratch_folder.hpp"
#include "xray/attenuation.hpp"
#include "xray/beam_spectrum.hpp"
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

TEST_F(XrayAttenuation, ASingleLineSpectrumIsBeerLambert) {
  const auto line = DepthConversion::polychromatic({{2104.0, 0.7}});
  const auto b = DepthConversion::beer_lambert(2104.0);
  for (const double t : {0.999, 0.9, 0.5, 0.1, 1e-6})
    EXPECT_NEAR(line.depth_m(t), b.depth_m(t), 1e-12 * b.depth_m(t)) << t;
  EXPECT_FALSE(line.extrapolated(1e-30));
}

TEST_F(XrayAttenuation, TwoLinesGiveTheirExactTransmissionAtEveryDepth) {
  // A soft line (mu = 20 / mm) with three times the photons of a hard one (2 / mm). The curve is
  // linear between its nodes, so -ln T is off by a few millionths where it bends most.
  const auto c = DepthConversion::polychromatic({{2000.0, 1.0}, {20000.0, 3.0}});
  for (const double um : {0.5, 1.0, 10.0, 50.0, 200.0, 1000.0, 5000.0}) {
    const double h = um * 1e-6;
    const double t = (std::exp(-2000.0 * h) + 3.0 * std::exp(-20000.0 * h)) / 4.0;
    EXPECT_NEAR(c.depth_m(t), h, 1e-5 * h) << um << " um";
    EXPECT_NEAR(c.transmission(h), t, 1e-5 * t) << um << " um";
  }
  // Deep down only the hard line is left: -ln T grows by its mu.
  EXPECT_NEAR(std::log(c.transmission(10e-3) / c.transmission(11e-3)), 2.0, 1e-9);
}

TEST_F(XrayAttenuation, KramersSpectrumFallsAsOneOverEnergyToTheTubeVoltage) {
  const auto s = kramers_spectrum(50.0, 10.0, 0.25);
  ASSERT_EQ(s.bins.size(), 160u);
  EXPECT_NEAR(s.bins.front().energy_kev, 10.125, 1e-12);
  EXPECT_NEAR(s.bins.back().energy_kev, 49.875, 1e-12);
  for (const auto& b : s.bins)  // (E0 - E) / E per keV, times the bin width
    EXPECT_NEAR(b.photons, 0.25 * (50.0 - b.energy_kev) / b.energy_kev, 1e-15);
  EXPECT_NEAR(s.bins[0].photons / s.bins[80].photons, (39.875 / 10.125) / (19.875 / 30.125), 1e-12);
  expect_error_containing([] { kramers_spectrum(8.0, 10.0, 0.25); }, "--tube-kv 8");
}

TEST_F(XrayAttenuation, AFilterTakesOffWhatItAttenuates) {
  const auto table = read_mass_attenuation_table(default_attenuation_csv());
  BeamSpectrum s{{{30.0, 1.0}, {50.0, 1.0}}};
  pass_through(s, table, parse_filter("Al:2"));
  for (const auto& b : s.bins) {
    const double mu = attenuation_per_m(mass_attenuation_cm2_g(table, "al", b.energy_kev), 2699.0);
    EXPECT_NEAR(b.photons, std::exp(-mu * 2e-3), 1e-15) << b.energy_kev;
  }
  EXPECT_GT(s.bins[1].photons, s.bins[0].photons);  // the plate hardens the beam
  EXPECT_GT(s.mean_energy_kev(), 40.0);
  expect_error_containing([&] { pass_through(s, table, parse_filter("cu:0.1:8960")); },
                          "no column for 'cu'");
}

TEST_F(XrayAttenuation, FiltersAreMaterialThicknessAndDensity) {
  const Filter al = parse_filter("AL:2");
  EXPECT_EQ(al.material, "al");
  EXPECT_DOUBLE_EQ(al.thickness_m, 2e-3);
  EXPECT_DOUBLE_EQ(al.density_kg_m3, 2699.0);
  const Filter own = parse_filter("ti6al4v:0.05:4420");
  EXPECT_DOUBLE_EQ(own.thickness_m, 5e-5);
  EXPECT_DOUBLE_EQ(own.density_kg_m3, 4420.0);
  expect_error_containing([] { parse_filter("cu:0.1"); }, "no known density");
  expect_error_containing([] { parse_filter("al"); }, "give MATERIAL:MM");
  expect_error_containing([] { parse_filter("al:-1"); }, "thickness '-1'");
  expect_error_containing([] { parse_filter("al:2:dense"); }, "density 'dense'");
  expect_error_containing([] { parse_filter("al:2:3:4"); }, "give MATERIAL:MM");
}

TEST_F(XrayAttenuation, DetectorsWeighThePhotonsTheyCount) {
  BeamSpectrum s{{{20.0, 1.0}, {40.0, 1.0}}};
  EXPECT_DOUBLE_EQ(s.mean_energy_kev(), 30.0);
  weight_by_energy(s);  // an integrating detector: twice the signal from a photon of twice the E
  EXPECT_DOUBLE_EQ(s.bins[1].photons / s.bins[0].photons, 2.0);
  weight_by_response(s, write("r.csv", "energy_kev,response\n10,1\n50,0\n"));
  EXPECT_DOUBLE_EQ(s.bins[0].photons, 20.0 * 0.75);
  EXPECT_DOUBLE_EQ(s.bins[1].photons, 40.0 * 0.25);
  const auto narrow = write("n.csv", "energy_kev,response\n25,1\n50,1\n");
  expect_error_containing([&] { weight_by_response(s, narrow); }, "no response at 20 keV");
}

TEST_F(XrayAttenuation, BeamHardeningLowersTheEffectiveAttenuationWithDepth) {
  // The study's tube (50 kV) through its 2 mm aluminium plate, on its Ti-6Al-4V powder.
  const auto table = read_mass_attenuation_table(default_attenuation_csv());
  const auto powder = read_composition(default_composition_csv());
  auto s = kramers_spectrum(50.0, table.energy_kev.front(), 0.25);
  pass_through(s, table, parse_filter("al:2"));
  std::vector<SpectralShare> shares;
  double photons = 0.0, mean_mu = 0.0;
  for (const auto& b : s.bins) {
    const double mu =
        attenuation_per_m(mixture_mass_attenuation(table, powder, b.energy_kev).cm2_g, 4430.0);
    shares.push_back({mu, b.photons});
    photons += b.photons;
    mean_mu += b.photons * mu;
  }
  mean_mu /= photons;
  const double hardest = shares.back().attenuation_per_m;
  const double softest = shares.front().attenuation_per_m;
  const auto c = DepthConversion::polychromatic(shares);
  const auto effective = [&](double h) { return -std::log(c.transmission(h)) / h; };
  EXPECT_NEAR(effective(0.1e-6), mean_mu, 1e-3 * mean_mu);  // the surface sees the mean
  double before = softest;
  for (const double um : {1.0, 5.0, 20.0, 50.0, 100.0, 200.0, 500.0}) {
    const double mu = effective(um * 1e-6);
    EXPECT_LT(mu, before) << um << " um";
    EXPECT_GT(mu, hardest) << um << " um";
    before = mu;
  }
  // So Beer-Lambert at the surface's mean attenuation reads a deep layer too thin.
  const double t = c.transmission(100e-6);
  EXPECT_GT(c.depth_m(t), -std::log(t) / mean_mu);
}

TEST_F(XrayAttenuation, BadSpectraNameFileAndLine) {
  const auto falling = write("f.csv", "energy_kev,relative_photons\n30,1\n20,1\n");
  expect_error_containing([&] { read_spectrum(falling); }, falling.string() + ":3: energy_kev");
  const auto negative = write("n.csv", "energy_kev,relative_photons\n30,-1\n");
  expect_error_containing([&] { read_spectrum(negative); }, negative.string() + ":2");
  const auto dark = write("d.csv", "energy_kev,relative_photons\n30,0\n40,0\n");
  expect_error_containing([&] { read_spectrum(dark); }, "no photons");
  const auto named = write("c.csv", "energy,photons\n30,1\n");
  expect_error_containing([&] { read_spectrum(named); }, "energy_kev");
  expect_error_containing([] { DepthConversion::polychromatic({{0.0, 1.0}}); }, "positive");
  expect_error_containing([] { DepthConversion::polychromatic({{1000.0, 0.0}}); }, "no photons");
}

}  // namespace
}  // namespace spreadsim::xray
