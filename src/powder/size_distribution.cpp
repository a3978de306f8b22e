#include "powder/size_distribution.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/standard_normal.hpp"

namespace spreadsim::powder {
namespace {

std::string micrometres(double diameter_m) {
  return format_number(diameter_m * 1e6, "um");
}

// The exponent k of the D^k weighting that turns a number distribution into the basis.
int weight_exponent(PercentileBasis basis) {
  return basis == PercentileBasis::volume ? 3 : 0;
}

void check_distribution(const LogNormalDistribution& d) {
  if (!(d.median_m > 0.0) || !std::isfinite(d.median_m))
    throw Error("log-normal distribution: median must be positive, got " + micrometres(d.median_m));
  if (!(d.sigma_ln > 0.0) || !std::isfinite(d.sigma_ln))
    throw Error("log-normal distribution: sigma_ln must be positive, got " +
                format_number(d.sigma_ln));
}

void check_fraction(double fraction) {
  if (!(fraction > 0.0 && fraction < 1.0))
    throw Error("percentile fraction must be in (0, 1), got " + format_number(fraction));
}

// The range's bounds in standard normal units of the D^k-weighted distribution, which is
// log-normal with ln median + k sigma^2 and the same sigma (Hatch-Choate).
struct StandardisedRange {
  double lower = 0.0, upper = 0.0;
};
StandardisedRange standardise(const LogNormalDistribution& d, const DiameterRange& range, int k) {
  check_distribution(d);
  if (!(range.min_m >= 0.0) || !(range.max_m > range.min_m))
    throw Error("diameter range: expected 0 <= min < max, got min " + micrometres(range.min_m) +
                ", max " + micrometres(range.max_m));
  const double mu = std::log(d.median_m) + k * d.sigma_ln * d.sigma_ln;
  const auto z = [&](double diameter_m) { return (std::log(diameter_m) - mu) / d.sigma_ln; };
  return {range.min_m > 0.0 ? z(range.min_m) : -std::numeric_limits<double>::infinity(),
          std::isfinite(range.max_m) ? z(range.max_m) : std::numeric_limits<double>::infinity()};
}

// Phi(upper) - Phi(lower), from whichever tail keeps the digits.
double normal_mass(const StandardisedRange& z) {
  if (z.lower > 0.0)
    return standard_normal_upper_tail(z.lower) - standard_normal_upper_tail(z.upper);
  return standard_normal_cdf(z.upper) - standard_normal_cdf(z.lower);
}

// E[D^k; min < D < max] = exp(k mu + k^2 sigma^2 / 2) * P_k(range) for a log-normal.
double partial_moment(const LogNormalDistribution& d, const DiameterRange& range, int k) {
  const double ln_scale = k * std::log(d.median_m) + 0.5 * k * k * d.sigma_ln * d.sigma_ln;
  return std::exp(ln_scale) * normal_mass(standardise(d, range, k));
}

double moment_ratio_diameter(const LogNormalDistribution& d, const DiameterRange& range, int p,
                             int q) {
  return std::pow(partial_moment(d, range, p) / partial_moment(d, range, q), 1.0 / (p - q));
}

void check_points(std::span<const PercentilePoint> points) {
  if (points.size() < 2) throw Error("log-normal fit: needs at least two percentiles");
  for (std::size_t i = 0; i < points.size(); ++i) {
    check_fraction(points[i].fraction);
    const std::string name = percentile_name(points[i].fraction);
    if (!(points[i].diameter_m > 0.0) || !std::isfinite(points[i].diameter_m))
      throw Error(name + " must be positive, got " + micrometres(points[i].diameter_m));
    if (i == 0) continue;
    const std::string previous = percentile_name(points[i - 1].fraction);
    if (!(points[i].fraction > points[i - 1].fraction))
      throw Error("log-normal fit: percentiles out of order, " + previous + " before " + name);
    if (!(points[i].diameter_m > points[i - 1].diameter_m))
      throw Error("percentiles must increase: " + previous + " = " +
                  micrometres(points[i - 1].diameter_m) + " is not below " + name + " = " +
                  micrometres(points[i].diameter_m));
  }
}

}  // namespace

std::string basis_name(PercentileBasis basis) {
  return basis == PercentileBasis::volume ? "volume" : "number";
}

double median_m(const LogNormalDistribution& d, PercentileBasis basis) {
  return d.median_m * std::exp(weight_exponent(basis) * d.sigma_ln * d.sigma_ln);
}

LogNormalDistribution from_median(double median_m, double sigma_ln, PercentileBasis basis) {
  return {median_m * std::exp(-weight_exponent(basis) * sigma_ln * sigma_ln), sigma_ln};
}

double percentile_m(const LogNormalDistribution& d, double fraction, PercentileBasis basis) {
  check_fraction(fraction);
  return median_m(d, basis) * std::exp(d.sigma_ln * standard_normal_quantile(fraction));
}

std::string percentile_name(double fraction) {
  return "D" + std::to_string(static_cast<long>(std::lround(fraction * 100.0)));
}

double LogNormalFit::residual_rms_ln() const {
  double sum = 0.0;
  for (double r : residual_ln) sum += r * r;
  return residual_ln.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(residual_ln.size()));
}

LogNormalFit fit_log_normal(std::span<const PercentilePoint> points, PercentileBasis basis) {
  check_points(points);
  const double n = static_cast<double>(points.size());
  double z_mean = 0.0, ln_mean = 0.0;
  std::vector<double> z(points.size()), ln_d(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    z[i] = standard_normal_quantile(points[i].fraction);
    ln_d[i] = std::log(points[i].diameter_m);
    z_mean += z[i] / n;
    ln_mean += ln_d[i] / n;
  }
  double zz = 0.0, z_ln = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    zz += (z[i] - z_mean) * (z[i] - z_mean);
    z_ln += (z[i] - z_mean) * (ln_d[i] - ln_mean);
  }
  const double sigma_ln = z_ln / zz;
  const double ln_median = ln_mean - sigma_ln * z_mean;
  LogNormalFit fit{
      from_median(std::exp(ln_median), sigma_ln, basis), basis, {points.begin(), points.end()}, {}};
  for (std::size_t i = 0; i < points.size(); ++i)
    fit.residual_ln.push_back(ln_d[i] - (ln_median + sigma_ln * z[i]));
  return fit;
}

LogNormalFit fit_d10_d50_d90(double d10_m, double d50_m, double d90_m, PercentileBasis basis) {
  const PercentilePoint points[] = {{0.1, d10_m}, {0.5, d50_m}, {0.9, d90_m}};
  return fit_log_normal(points, basis);
}

ShareOutside share_outside(const LogNormalDistribution& d, const DiameterRange& range,
                           PercentileBasis basis) {
  const auto z = standardise(d, range, weight_exponent(basis));
  return {standard_normal_cdf(z.lower), standard_normal_upper_tail(z.upper)};
}

double truncated_percentile_m(const LogNormalDistribution& d, const DiameterRange& range,
                              double fraction, PercentileBasis basis) {
  check_fraction(fraction);
  const auto z = standardise(d, range, weight_exponent(basis));
  const double p = standard_normal_cdf(z.lower) + fraction * normal_mass(z);
  return median_m(d, basis) * std::exp(d.sigma_ln * standard_normal_quantile(p));
}

MeanDiameters mean_diameters(const LogNormalDistribution& d, const DiameterRange& range) {
  return {moment_ratio_diameter(d, range, 1, 0), moment_ratio_diameter(d, range, 3, 0),
          moment_ratio_diameter(d, range, 3, 2), moment_ratio_diameter(d, range, 4, 3)};
}

double sample_percentile_m(std::span<const double> sorted_m, double fraction,
                           PercentileBasis basis) {
  check_fraction(fraction);
  if (sorted_m.empty()) throw Error("sample percentile: the sample is empty");
  const auto weight = [basis](double diameter_m) {
    return basis == PercentileBasis::volume ? diameter_m * diameter_m * diameter_m : 1.0;
  };
  double total = 0.0;
  for (double diameter_m : sorted_m) total += weight(diameter_m);
  // Walk the midpoints of the cumulative weight until the one past `fraction`.
  double below = 0.0, previous_mid = 0.0;
  for (std::size_t i = 0; i < sorted_m.size(); ++i) {
    const double mid = (below + 0.5 * weight(sorted_m[i])) / total;
    if (mid >= fraction) {
      if (i == 0) return sorted_m[0];
      const double t = (fraction - previous_mid) / (mid - previous_mid);
      return sorted_m[i - 1] + t * (sorted_m[i] - sorted_m[i - 1]);
    }
    below += weight(sorted_m[i]);
    previous_mid = mid;
  }
  return sorted_m.back();
}

DiameterSampler::DiameterSampler(const LogNormalDistribution& distribution, double min_m,
                                 double max_m, std::uint64_t seed)
    : ln_median_(std::log(distribution.median_m)),
      sigma_ln_(distribution.sigma_ln),
      range_{min_m, max_m},
      acceptance_(normal_mass(standardise(distribution, range_, 0))),
      bits_(seed) {
  // Below this, redrawing would take millions of draws per diameter: the range is a mistake.
  constexpr double kMinAcceptance = 1e-6;
  if (!(acceptance_ >= kMinAcceptance))
    throw Error("diameter range " + micrometres(min_m) + " to " + micrometres(max_m) +
                " holds only " + format_number(acceptance_) + " of the distribution");
}

double DiameterSampler::next() {
  for (;;) {
    const double z = standard_normal_quantile(open_unit_interval(bits_()));
    const double diameter_m = std::exp(ln_median_ + sigma_ln_ * z);
    if (diameter_m >= range_.min_m && diameter_m <= range_.max_m) return diameter_m;
  }
}

std::vector<double> DiameterSampler::sample(std::size_t count) {
  std::vector<double> diameters_m(count);
  for (double& diameter_m : diameters_m) diameter_m = next();
  return diameters_m;
}

}  // namespace spreadsim::powder
