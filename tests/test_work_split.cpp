// Splitting rows over threads by their estimated cost (dem/work_split.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <vector>

#include "dem/work_split.hpp"

namespace spreadsim::dem {
namespace {

double cost_of(const std::vector<double>& cost, std::uint32_t begin, std::uint32_t end) {
  return std::accumulate(cost.begin() + begin, cost.begin() + end, 0.0);
}

TEST(WorkSplit, EqualRowsSplitIntoEqualCounts) {
  const std::vector<double> cost(10, 1.0);
  EXPECT_EQ(split_by_cost(cost, 2), (std::vector<std::uint32_t>{0, 5, 10}));
  EXPECT_EQ(split_by_cost(cost, 1), (std::vector<std::uint32_t>{0, 10}));
}

// Rows of a dense region (many pairs within reach, the floor's contacts) count for more: the
// parts get about equal cost, not equal rows, each within one row's cost of an even share.
TEST(WorkSplit, CostlyRowsGoToSmallerParts) {
  std::vector<double> cost(1000, 1.0);
  for (std::size_t i = 0; i < 200; ++i) cost[i] = 8.0;
  const auto bounds = split_by_cost(cost, 4);
  ASSERT_EQ(bounds.size(), 5u);
  EXPECT_EQ(bounds.front(), 0u);
  EXPECT_EQ(bounds.back(), 1000u);
  const double share = cost_of(cost, 0, 1000) / 4;
  for (int t = 0; t < 4; ++t)
    EXPECT_NEAR(cost_of(cost, bounds[t], bounds[t + 1]), share, 8.0) << "part " << t;
  EXPECT_LT(bounds[1], 200u);  // the first part is all dense rows
}

TEST(WorkSplit, MorePartsThanRowsLeavesSomeEmpty) {
  const std::vector<double> cost{1.0, 1.0, 1.0};
  const auto bounds = split_by_cost(cost, 5);
  ASSERT_EQ(bounds.size(), 6u);
  EXPECT_EQ(bounds.front(), 0u);
  EXPECT_EQ(bounds.back(), 3u);
  EXPECT_TRUE(std::is_sorted(bounds.begin(), bounds.end()));
  EXPECT_TRUE(split_by_cost({}, 2) == (std::vector<std::uint32_t>{0, 0, 0}));
}

}  // namespace
}  // namespace spreadsim::dem
