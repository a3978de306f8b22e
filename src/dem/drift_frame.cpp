#include "dem/drift_frame.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>

#include "dem/threading.hpp"

namespace spreadsim::dem {

namespace {

// Enough particles for a median of the whole powder, few enough to cost nothing beside a build.
constexpr std::size_t kMedianSample = 4096;

double median_of(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

Vec3 median_velocity(const std::vector<Vec3>& velocity) {
  const std::size_t stride = std::max<std::size_t>(1, velocity.size() / kMedianSample);
  std::vector<double> x, y, z;
  for (std::size_t i = 0; i < velocity.size(); i += stride) {
    x.push_back(velocity[i].x);
    y.push_back(velocity[i].y);
    z.push_back(velocity[i].z);
  }
  return {median_of(std::move(x)), median_of(std::move(y)), median_of(std::move(z))};
}

// The fastest particle's squared speed relative to `median` and at rest, in one pass.
std::pair<double, double> fastest_squared(const std::vector<Vec3>& velocity, const Vec3& median) {
  double relative = 0.0, at_rest = 0.0;
  const auto n = static_cast<std::int64_t>(velocity.size());
#pragma omp parallel for reduction(max : relative, at_rest) if (worth_threading(velocity.size()))
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3& v = velocity[static_cast<std::size_t>(i)];
    relative = std::max(relative, norm_squared(v - median));
    at_rest = std::max(at_rest, norm_squared(v));
  }
  return {relative, at_rest};
}

}  // namespace

Vec3 common_drift_per_step(const std::vector<Vec3>& velocity, const std::array<bool, 3>& periodic,
                           double dt) {
  if (velocity.empty()) return {};
  Vec3 median = median_velocity(velocity);
  if (periodic[0]) median.x = 0.0;
  if (periodic[1]) median.y = 0.0;
  if (periodic[2]) median.z = 0.0;
  const auto [relative, at_rest] = fastest_squared(velocity, median);
  const bool no_faster = relative <= at_rest;
  const bool together = norm_squared(median) >= 0.25 * relative;
  return no_faster && together ? dt * median : Vec3{};
}

}  // namespace spreadsim::dem
