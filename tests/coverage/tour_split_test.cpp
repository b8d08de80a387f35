// Sharing a team's views: the tour against exhaustive search on small instances, the cut into pieces of
// about equal cost, and the min-max assignment of pieces to members.

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "coverage/tour_split.h"

namespace si::coverage {
namespace {

TEST(CoverageTours, StopsOnALineAreCutIntoEqualHalves) {
  std::vector<Vec3> stops;
  for (int i = 9; i >= 0; --i) stops.emplace_back(i * 10.0, 0, 5);  // listed backwards
  const TourCost cost{2.0, 1.0};
  const auto pieces = SplitTour(Vec3(-5, 0, 5), stops, 2, cost);
  ASSERT_EQ(pieces.size(), 2u);
  // The tour runs from x = 0 to x = 90 (indices 9, 8, ..., 0); each piece costs about the same.
  EXPECT_EQ(pieces[0], (std::vector<int>{9, 8, 7, 6, 5}));
  EXPECT_EQ(pieces[1], (std::vector<int>{4, 3, 2, 1, 0}));
}

TEST(CoverageTours, EveryStopIsInExactlyOnePiece) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-50, 50);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Vec3> stops(static_cast<std::size_t>(rng() % 30));
    for (Vec3& s : stops) s = Vec3(u(rng), u(rng), 10 + 0.1 * u(rng));
    const int parts = 1 + static_cast<int>(rng() % 4);
    const auto pieces = SplitTour(Vec3::Zero(), stops, parts, TourCost{});
    ASSERT_EQ(pieces.size(), static_cast<std::size_t>(parts));
    std::vector<int> all;
    for (const auto& p : pieces) all.insert(all.end(), p.begin(), p.end());
    std::sort(all.begin(), all.end());
    std::vector<int> expected(stops.size());
    std::iota(expected.begin(), expected.end(), 0);
    EXPECT_EQ(all, expected);
  }
}

// The one-piece tour (nearest neighbour, 2-opt and or-opt) against every order of up to 7 stops: never
// more than a quarter longer than the best, and optimal on most.
TEST(CoverageTours, TheTourIsNearTheExhaustiveOptimum) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 40);
  int optimal = 0;
  const int trials = 60;
  const TourCost cost{1.0, 0.0};
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<Vec3> stops(static_cast<std::size_t>(3 + rng() % 5));
    for (Vec3& s : stops) s = Vec3(u(rng), u(rng), 0);
    const Vec3 start(u(rng), u(rng), 0);
    const auto pieces = SplitTour(start, stops, 1, cost);
    const double ours = PathCost(start, stops, pieces[0], cost);
    std::vector<int> order(stops.size());
    std::iota(order.begin(), order.end(), 0);
    double best = 1e18;
    do {
      best = std::min(best, PathCost(start, stops, order, cost));
    } while (std::next_permutation(order.begin(), order.end()));
    EXPECT_LE(ours, 1.25 * best + 1e-9) << "trial " << trial;
    EXPECT_GE(ours, best - 1e-9);
    optimal += ours <= best + 1e-9 ? 1 : 0;
  }
  EXPECT_GE(optimal, trials * 2 / 3);
}

TEST(CoverageTours, PiecesGoToTheMembersNearThem) {
  const std::vector<Vec3> stops = {Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(100, 0, 0), Vec3(110, 0, 0)};
  const std::vector<std::vector<int>> pieces = {{0, 1}, {2, 3}};
  const TourCost cost{1.0, 0.0};
  // Member 0 waits at the far end, member 1 at the near one.
  EXPECT_EQ(AssignPieces(std::vector<Vec3>{Vec3(120, 0, 0), Vec3(-5, 0, 0)}, stops, pieces, cost),
            (std::vector<int>{1, 0}));
  EXPECT_EQ(AssignPieces(std::vector<Vec3>{Vec3(-5, 0, 0), Vec3(120, 0, 0)}, stops, pieces, cost),
            (std::vector<int>{0, 1}));
}

}  // namespace
}  // namespace si::coverage
