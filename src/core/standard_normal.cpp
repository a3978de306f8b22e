#include "core/standard_normal.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"

namespace spreadsim {
namespace {

// Acklam's rational approximation of the normal quantile (relative error 1.15e-9; P. J. Acklam,
// "An algorithm for computing the inverse normal cumulative distribution function", 2003), for
// p in (0, 0.5]; the upper half follows by symmetry, so 1 - p never loses digits.
double acklam_lower_half(double p) {
  constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                          1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                          6.680131188771972e+01, -1.328068155288572e+01};
  constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                          -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                          3.754408661907416e+00};
  constexpr double kLowRegion = 0.02425;
  if (p < kLowRegion) {
    const double q = std::sqrt(-2.0 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  const double q = p - 0.5;
  const double r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
}

// One Halley step on Phi(z) - p = 0 takes Acklam's 1e-9 to double precision (Acklam, ibid.).
double halley_refine(double z, double p) {
  const double error = standard_normal_cdf(z) - p;
  const double u = error * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * z * z);
  return z - u / (1.0 + 0.5 * z * u);
}

}  // namespace

double standard_normal_cdf(double z) {
  return 0.5 * std::erfc(-z / std::numbers::sqrt2);
}

double standard_normal_upper_tail(double z) {
  return 0.5 * std::erfc(z / std::numbers::sqrt2);
}

double standard_normal_quantile(double p) {
  if (!(p > 0.0 && p < 1.0))
    throw Error("normal quantile: probability must be in (0, 1), got " + std::to_string(p));
  if (p > 0.5) return -standard_normal_quantile(1.0 - p);
  return halley_refine(acklam_lower_half(p), p);
}

double open_unit_interval(std::uint64_t bits) {
  return (static_cast<double>(bits >> 12) + 0.5) * 0x1p-52;
}

}  // namespace spreadsim
