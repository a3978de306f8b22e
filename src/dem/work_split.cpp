#include "dem/work_split.hpp"

#include <algorithm>

namespace spreadsim::dem {

std::vector<std::uint32_t> split_by_cost(std::span<const double> cost, int parts) {
  const auto rows = static_cast<std::uint32_t>(cost.size());
  std::vector<double> before(cost.size() + 1, 0.0);  // summed cost of rows [0, i)
  for (std::size_t i = 0; i < cost.size(); ++i) before[i + 1] = before[i] + cost[i];
  std::vector<std::uint32_t> bounds(static_cast<std::size_t>(parts) + 1, rows);
  bounds[0] = 0;
  for (int t = 1; t < parts; ++t) {
    const double target = before.back() * t / parts;
    const auto first_past = std::lower_bound(before.begin() + bounds[t - 1], before.end(), target);
    bounds[t] =
        static_cast<std::uint32_t>(std::min<std::ptrdiff_t>(first_past - before.begin(), rows));
  }
  return bounds;
}

}  // namespace spreadsim::dem
