#pragma once
// Linear interpolation through nodes, continued past both ends with the end segments: the one
// rule behind log-log attenuation tables and calibration curves.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace spreadsim::xray {

// x strictly increasing, at least two nodes (callers check).
inline double piecewise_linear(const std::vector<double>& x, const std::vector<double>& y,
                               double at) {
  const auto upper = std::upper_bound(x.begin() + 1, x.end() - 1, at);
  const auto k = static_cast<std::size_t>(upper - x.begin());
  const double t = (at - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + t * (y[k] - y[k - 1]);
}

}  // namespace spreadsim::xray
