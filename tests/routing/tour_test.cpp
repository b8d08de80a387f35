// The tour: greedy takes the nearest next, 2-opt improves on it and never lengthens it.

#include "routing/tour.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace si::routing {
namespace {

TEST(TourTest, GreedyTakesTheNearestNext) {
  const std::vector<Vec3> points = {Vec3(5, 0, 0), Vec3(1, 0, 0), Vec3(3, 0, 0)};
  EXPECT_EQ(GreedyTour(Vec3::Zero(), points), (std::vector<int>{1, 2, 0}));
  EXPECT_DOUBLE_EQ(TourLength(Vec3::Zero(), points, {1, 2, 0}), 5.0);
}

TEST(TourTest, TwoOptImprovesOnGreedy) {
  // Start at the origin; points at x = 1, -2, 4, -8 (hand-worked). Greedy: 1, -2, 4, -8 = 1 + 3 + 6 + 12 = 22.
  // Best open paths: 1, 4, -2, -8 = 1 + 3 + 6 + 6 = 16 and 4, 1, -2, -8 = 4 + 3 + 3 + 6 = 16 (a tie);
  // -2, -8, 1, 4 = 2 + 6 + 9 + 3 = 20. 2-opt reaches 16.
  const std::vector<Vec3> points = {Vec3(1, 0, 0), Vec3(-2, 0, 0), Vec3(4, 0, 0), Vec3(-8, 0, 0)};
  const auto greedy = GreedyTour(Vec3::Zero(), points);
  EXPECT_EQ(greedy, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_DOUBLE_EQ(TourLength(Vec3::Zero(), points, greedy), 22.0);
  const auto better = TwoOpt(Vec3::Zero(), points, greedy);
  EXPECT_LT(TourLength(Vec3::Zero(), points, better), 22.0);
  EXPECT_DOUBLE_EQ(TourLength(Vec3::Zero(), points, better), 16.0);  // the optimum
  EXPECT_EQ(better.back(), 3);                                       // both optima end at -8
}

TEST(TourTest, TwoOptNeverLengthensATour) {
  std::vector<Vec3> points;
  for (int i = 0; i < 12; ++i) points.emplace_back((i * 7) % 11, (i * 5) % 13, (i * 3) % 4);
  const auto greedy = GreedyTour(Vec3::Zero(), points);
  const auto improved = TwoOpt(Vec3::Zero(), points, greedy);
  EXPECT_LE(TourLength(Vec3::Zero(), points, improved), TourLength(Vec3::Zero(), points, greedy) + 1e-12);
  auto sorted = improved;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 12; ++i) EXPECT_EQ(sorted[static_cast<std::size_t>(i)], i);  // a permutation
}

}  // namespace
}  // namespace si::routing
