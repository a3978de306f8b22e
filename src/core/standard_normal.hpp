#pragma once
// The standard normal distribution's CDF and quantile, written out so that log-normal fits,
// diameter samples and surface-energy scatter do not depend on a standard library's
// std::normal_distribution (whose algorithm differs between libstdc++, libc++ and MSVC).
#include <cstdint>

namespace spreadsim {

// Phi(z) = P(Z <= z).
double standard_normal_cdf(double z);
// Phi(z) for z -> +inf without cancellation: P(Z > z).
double standard_normal_upper_tail(double z);
// z with Phi(z) = p, for p in (0, 1); full double precision.
double standard_normal_quantile(double p);
// Uniform in (0, 1), never 0 or 1, from 64 random bits: the top 52 plus one half, exact in a
// double (what the quantile is given for a normal draw).
double open_unit_interval(std::uint64_t bits);

}  // namespace spreadsim
