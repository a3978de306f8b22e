// Powder size distributions (DESIGN.md section 3, "Powder"): the log-normal fit to D10/D50/D90,
// Hatch-Choate between bases, truncated reproducible sampling, the self-similarity rule and the
// cohesion/gravity ratios, and `spreadsim powder` end to end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "core/error.hpp"
#include "core/standard_normal.hpp"
#include "powder/self_similarity.hpp"
#include "powder/size_distribution.hpp"

namespace {

using spreadsim::powder::PercentileBasis;
namespace powder = spreadsim::powder;

constexpr double kZ90 = 1.2815515655446004;  // standard normal quantile of 0.9
constexpr double kFractions[] = {0.1, 0.5, 0.9};

// The study's simulated powder (data/reference/powders.csv, model_15_45).
powder::LogNormalFit study_fit(PercentileBasis basis = PercentileBasis::number) {
  return powder::fit_d10_d50_d90(23.4e-6, 31.5e-6, 43.4e-6, basis);
}

std::string error_of(auto&& call) {
  try {
    call();
  } catch (const spreadsim::Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(PowderNormal, QuantileHasDoublePrecisionAndInvertsTheCdf) {
  EXPECT_NEAR(spreadsim::standard_normal_quantile(0.1), -kZ90, 1e-15);
  EXPECT_NEAR(spreadsim::standard_normal_quantile(0.9), kZ90, 1e-15);
  EXPECT_EQ(spreadsim::standard_normal_quantile(0.5), 0.0);
  for (double p : {1e-12, 1e-6, 0.01, 0.3, 0.7, 0.99, 1 - 1e-9})
    EXPECT_NEAR(spreadsim::standard_normal_cdf(spreadsim::standard_normal_quantile(p)) / p, 1.0,
                1e-12)
        << p;
}

TEST(PowderFit, RecoversAnExactLogNormal) {
  const double median_m = 30e-6, sigma_ln = 0.3;
  const double d10 = median_m * std::exp(-sigma_ln * kZ90),
               d90 = median_m * std::exp(sigma_ln * kZ90);
  const auto fit = powder::fit_d10_d50_d90(d10, median_m, d90, PercentileBasis::number);
  EXPECT_NEAR(fit.distribution.median_m / median_m, 1.0, 1e-13);
  EXPECT_NEAR(fit.distribution.sigma_ln / sigma_ln, 1.0, 1e-13);
  EXPECT_LT(fit.residual_rms_ln(), 1e-13);
  for (const auto& point : fit.given)
    EXPECT_NEAR(powder::percentile_m(fit.distribution, point.fraction, PercentileBasis::number) /
                    point.diameter_m,
                1.0, 1e-13);
}

TEST(PowderFit, StudyPsdWithinTheLeastSquaresResidual) {
  const auto fit = study_fit();
  // By hand: z is symmetric, so sigma = ln(D90/D10) / (2 z90) and ln median = mean of ln D.
  EXPECT_NEAR(fit.distribution.sigma_ln, std::log(43.4 / 23.4) / (2 * kZ90), 1e-14);
  EXPECT_NEAR(fit.distribution.median_m, std::cbrt(23.4e-6 * 31.5e-6 * 43.4e-6), 1e-18);
  EXPECT_NEAR(fit.residual_rms_ln(), 0.0054731, 1e-7);
  std::cout << "study PSD fit: sigma_ln " << fit.distribution.sigma_ln << ", median "
            << fit.distribution.median_m * 1e6 << " um, residual rms (ln D) "
            << fit.residual_rms_ln() << "\n";
  for (std::size_t i = 0; i < fit.given.size(); ++i) {
    const auto& point = fit.given[i];
    const double fitted_m =
        powder::percentile_m(fit.distribution, point.fraction, PercentileBasis::number);
    std::cout << "  " << powder::percentile_name(point.fraction) << ": given "
              << point.diameter_m * 1e6 << " um, fitted " << fitted_m * 1e6 << " um, residual "
              << fit.residual_ln[i] << "\n";
    EXPECT_NEAR(std::log(point.diameter_m / fitted_m), fit.residual_ln[i], 1e-13);
    EXPECT_LE(std::abs(fit.residual_ln[i]), 0.0078);
  }
}

TEST(PowderFit, HatchChoateRoundTripBetweenBases) {
  const auto volume_fit = study_fit(PercentileBasis::volume);
  const auto& d = volume_fit.distribution;
  const double sigma_ln =
      0.24100607238546792;  // as in the number fit: the basis only moves the median
  EXPECT_NEAR(d.sigma_ln, sigma_ln, 1e-14);
  EXPECT_NEAR(d.median_m, 31.744759918069e-6 * std::exp(-3 * sigma_ln * sigma_ln), 1e-16);
  EXPECT_NEAR(powder::median_m(d, PercentileBasis::volume) * 1e6, 31.744759918069, 1e-9);
  EXPECT_NEAR(powder::median_m(d, PercentileBasis::number) * 1e6, 26.6683, 1e-4);
  for (double fraction : kFractions)
    EXPECT_NEAR(
        powder::percentile_m(d, fraction, PercentileBasis::volume) /
            powder::percentile_m(study_fit().distribution, fraction, PercentileBasis::number),
        1.0, 1e-14);
  for (auto basis : {PercentileBasis::number, PercentileBasis::volume}) {
    const auto back = powder::from_median(powder::median_m(d, basis), d.sigma_ln, basis);
    EXPECT_NEAR(back.median_m / d.median_m, 1.0, 1e-15);
  }
}

TEST(PowderFit, RejectsPercentilesOutOfOrderOrNotPositive) {
  const auto number = PercentileBasis::number;
  EXPECT_NE(error_of([&] {
              powder::fit_d10_d50_d90(31.5e-6, 31.5e-6, 43.4e-6, number);
            }).find("percentiles must increase: D10 = 31.5 um is not below D50 = 31.5 um"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              powder::fit_d10_d50_d90(23.4e-6, 50e-6, 43.4e-6, number);
            }).find("D50 = 50 um is not below D90"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              powder::fit_d10_d50_d90(-23.4e-6, 31.5e-6, 43.4e-6, number);
            }).find("D10 must be positive, got -23.4 um"),
            std::string::npos);
}

TEST(PowderMeans, UntruncatedMomentsMatchTheClosedForm) {
  const powder::LogNormalDistribution d{30e-6, 0.25};
  const auto means = powder::mean_diameters(d, {});
  const double s2 = 0.25 * 0.25;
  EXPECT_NEAR(means.number_mean_m / (30e-6 * std::exp(0.5 * s2)), 1.0, 1e-14);
  EXPECT_NEAR(means.mean_volume_m / (30e-6 * std::exp(1.5 * s2)), 1.0, 1e-14);
  EXPECT_NEAR(means.sauter_mean_m / (30e-6 * std::exp(2.5 * s2)), 1.0, 1e-14);
  EXPECT_NEAR(means.volume_weighted_mean_m / (30e-6 * std::exp(3.5 * s2)), 1.0, 1e-14);
}

struct SampleCheck {
  powder::DiameterRange range;
  double tolerance;
};

// Sample percentiles (both bases) and the number mean against the truncated distribution.
void expect_sample_matches(const std::vector<double>& diameters_m,
                           const powder::LogNormalDistribution& d, const SampleCheck& check) {
  std::vector<double> sorted_m = diameters_m;
  std::sort(sorted_m.begin(), sorted_m.end());
  EXPECT_GE(sorted_m.front(), check.range.min_m);
  EXPECT_LE(sorted_m.back(), check.range.max_m);
  for (auto basis : {PercentileBasis::number, PercentileBasis::volume})
    for (double fraction : kFractions)
      EXPECT_NEAR(powder::sample_percentile_m(sorted_m, fraction, basis) /
                      powder::truncated_percentile_m(d, check.range, fraction, basis),
                  1.0, check.tolerance)
          << powder::percentile_name(fraction) << " " << powder::basis_name(basis);
  double sum_m = 0.0;
  for (double x : sorted_m) sum_m += x;
  EXPECT_NEAR(sum_m / sorted_m.size() / powder::mean_diameters(d, check.range).number_mean_m, 1.0,
              check.tolerance);
}

TEST(PowderSampler, StudyPsdTruncatedAt88umMatchesItsQuantiles) {
  const auto d = study_fit().distribution;
  powder::DiameterSampler sampler(d, 0.0, 88e-6, 42);
  const auto diameters_m = sampler.sample(200000);
  expect_sample_matches(diameters_m, d, {{0.0, 88e-6}, 0.01});
}

TEST(PowderSampler, TightRangeIsResampledNotClamped) {
  const auto d = study_fit().distribution;
  const powder::DiameterRange range{28e-6, 36e-6};  // keeps about 40 % of the particles
  powder::DiameterSampler sampler(d, range.min_m, range.max_m, 7);
  const auto diameters_m = sampler.sample(200000);
  expect_sample_matches(diameters_m, d, {range, 0.01});
  // Clamping would pile the rejected 60 % onto the two bounds.
  EXPECT_EQ(std::count(diameters_m.begin(), diameters_m.end(), range.min_m), 0);
  EXPECT_EQ(std::count(diameters_m.begin(), diameters_m.end(), range.max_m), 0);
  EXPECT_NEAR(sampler.acceptance(),
              1.0 - powder::share_outside(d, range, PercentileBasis::number).below -
                  powder::share_outside(d, range, PercentileBasis::number).above,
              1e-15);
}

TEST(PowderSampler, SameSeedSameDiametersOtherSeedOthers) {
  const auto d = study_fit().distribution;
  const auto first = powder::DiameterSampler(d, 0.0, 88e-6, 2024).sample(1000);
  EXPECT_EQ(powder::DiameterSampler(d, 0.0, 88e-6, 2024).sample(1000), first);
  const auto other = powder::DiameterSampler(d, 0.0, 88e-6, 2025).sample(1000);
  EXPECT_NE(other, first);
  // The stream is pinned: mt19937_64 is fixed by the standard and the transform is ours.
  const auto pinned = powder::DiameterSampler(d, 0.0, 88e-6, 1).sample(3);
  const double expected_m[] = {2.430379155722892e-05, 2.4372103773435835e-05,
                               3.0820564232461812e-05};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(pinned[i] / expected_m[i], 1.0, 1e-14) << i;
}

TEST(PowderSampler, RangeHoldingAlmostNothingIsAnError) {
  const auto d = study_fit().distribution;
  EXPECT_NE(error_of([&] { powder::DiameterSampler(d, 200e-6, 300e-6, 1); }).find("holds only"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              powder::DiameterSampler(d, 50e-6, 40e-6, 1);
            }).find("expected 0 <= min < max"),
            std::string::npos);
}

TEST(PowderSelfSimilarity, RuleAndRatiosAgainstHandNumbers) {
  // (27 / 10)^2 * 0.08 = 0.5832 mJ/m^2; the study's factor 8 needs a D50 ratio of sqrt(8).
  EXPECT_NEAR(powder::self_similar_surface_energy_j_m2(0.08e-3, 27e-6, 10e-6), 0.5832e-3, 1e-15);
  EXPECT_NEAR(powder::self_similar_surface_energy_j_m2(0.08e-3, std::sqrt(8.0) * 10e-6, 10e-6),
              0.64e-3, 1e-15);
  // 0.64e-3 / (4430 * 9.81 * 15.75e-6^2) = 59.3671; pull-off/weight = 1.5 times that.
  const powder::CohesivePowder study{0.64e-3, 4430.0, 31.5e-6};
  EXPECT_NEAR(powder::cohesion_gravity_ratio(study), 59.36714, 1e-5);
  EXPECT_NEAR(powder::pull_off_weight_ratio(study), 89.05071, 1e-5);
  // The model (coarse sizes, gamma_fine) has the fine powder's ratio: 0.08e-3 / (4430 9.81 5e-6^2).
  const powder::CohesivePowder fine{0.08e-3, 4430.0, 10e-6};
  const powder::CohesivePowder model{0.5832e-3, 4430.0, 27e-6};
  EXPECT_NEAR(powder::cohesion_gravity_ratio(fine), 73.63381, 1e-5);
  EXPECT_NEAR(powder::cohesion_gravity_ratio(model) / powder::cohesion_gravity_ratio(fine), 1.0,
              1e-14);
  EXPECT_NE(error_of([] {
              powder::cohesion_gravity_ratio({0.64e-3, -1.0, 31.5e-6});
            }).find("density must be positive"),
            std::string::npos);
}

class PowderCli : public spreadsim::test::CliTest {
 protected:
  int run(const std::string& arguments) const { return CliTest::run("powder " + arguments); }
  std::string read(const std::string& name) const { return text_of(dir_ / name); }
  // The numbers printed after `label` on its line of stdout, separated by single spaces.
  std::string columns_after(const std::string& label) const {
    std::istringstream lines(read("stdout.txt"));
    for (std::string line; std::getline(lines, line);) {
      const auto at = line.find(label);
      if (at == std::string::npos) continue;
      std::istringstream words(line.substr(at + label.size()));
      std::string columns, word;
      while (words >> word) columns += (columns.empty() ? "" : " ") + word;
      return columns;
    }
    return "no line '" + label + "'";
  }
  void expect_output(const std::string& file, const std::string& text) const {
    EXPECT_NE(read(file).find(text), std::string::npos) << "missing '" << text << "' in:\n"
                                                        << read(file);
  }
};

TEST_F(PowderCli, FitPrintsTheStudyPsdAndWritesASample) {
  const auto csv = dir_ / "diameters.csv";
  ASSERT_EQ(run("fit --d10-um 23.4 --d50-um 31.5 --d90-um 43.4 --cutoff-um 88 --sample 2000 --seed "
                "5 --out " +
                csv.string()),
            0)
      << read("stderr.txt");
  for (const char* text :
       {"sigma_ln: 0.2410", "median, number basis: 31.745 um", "median, volume basis: 37.788 um",
        "rms 0.00547", "gamma/(rho g r^2): 59.37", "R* = r/2: 89.05",
        "sample: 2000 diameters, seed 5"})
    expect_output("stdout.txt", text);
  std::ifstream in(csv);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "diameter_m");
  int rows = 0;
  while (std::getline(in, line)) {
    const double d = std::stod(line);
    EXPECT_GT(d, 0.0);
    EXPECT_LE(d, 88e-6);
    ++rows;
  }
  EXPECT_EQ(rows, 2000);
}

TEST_F(PowderCli, ScalePrintsGammaFineAndEqualRatios) {
  ASSERT_EQ(run("scale --gamma-mj-m2 0.08 --d50-coarse-um 27.0 --d50-fine-um 10"), 0)
      << read("stderr.txt");
  expect_output("stdout.txt", "gamma_fine: 0.5832 mJ/m^2");
  expect_output("stdout.txt", "(27 um / 10 um)^2 = 7.29");
  // Columns: gamma_mJ_m2, D50_um, gamma/(rho g r^2), pull-off/weight.
  EXPECT_EQ(columns_after("coarse powder, gamma_coarse"), "0.08 27 10.1 15.15");
  EXPECT_EQ(columns_after("fine powder, gamma_coarse"), "0.08 10 73.63 110.5");
  EXPECT_EQ(columns_after("model: coarse sizes, gamma_fine"), "0.5832 27 73.63 110.5");
}

TEST_F(PowderCli, BadInputFailsWithAClearMessage) {
  EXPECT_NE(run("fit --d10-um 35 --d50-um 31.5 --d90-um 43.4 --cutoff-um 88"), 0);
  expect_output(
      "stderr.txt",
      "spreadsim: error: percentiles must increase: D10 = 35 um is not below D50 = 31.5 um");
  EXPECT_NE(run("fit --d10-um -23.4 --d50-um 31.5 --d90-um 43.4 --cutoff-um 88"), 0);
  expect_output("stderr.txt", "D10 must be positive, got -23.4 um");
  EXPECT_NE(run("fit --d10-um 23.4 --d50-um 31.5 --d90-um 43.4 --cutoff-um 88 --basis mass"), 0);
  expect_output("stderr.txt", "--basis");
  EXPECT_NE(run("scale --gamma-mj-m2 0.08 --d50-coarse-um 27 --d50-fine-um -10"), 0);
  expect_output("stderr.txt", "fine D50 must be positive");
}

}  // namespace
