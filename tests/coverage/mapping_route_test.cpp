// The explorers' mapping plan, from the boxes alone: clusters, the share of each team, the loops.

#include <gtest/gtest.h>

#include <cmath>

#include "coverage/mapping_route.h"

namespace si::coverage {
namespace {

OrientedBox Box(const Vec3& c, const Vec3& s) { return OrientedBox{c, s, Mat3::Identity()}; }

TEST(CoverageMapping, BoxesCloseTogetherShareACluster) {
  // Two boxes 4 m apart and one 100 m away.
  const std::vector<OrientedBox> boxes = {Box(Vec3(0, 0, 10), Vec3(10, 10, 20)), Box(Vec3(14, 0, 10), Vec3(10, 10, 20)),
                                          Box(Vec3(120, 0, 10), Vec3(10, 10, 20))};
  const std::vector<BoxCluster> c = ClusterBoxes(boxes, 5.0);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].boxes, (std::vector<int>{0, 1}));
  EXPECT_EQ(c[1].boxes, (std::vector<int>{2}));
  EXPECT_NEAR(c[0].min_m.x(), -5.0, 1e-12);
  EXPECT_NEAR(c[0].max_m.x(), 19.0, 1e-12);
  EXPECT_NEAR(c[0].area_m2, 2 * 2 * (100 + 200 + 200), 1e-9);
  EXPECT_EQ(ClusterBoxes(boxes, 3.0).size(), 3u);  // 4 m apart: not within 3 m
}

TEST(CoverageMapping, TeamsGetSharesOfTheAreaInProportionToTheirSize) {
  std::vector<OrientedBox> boxes;
  for (int i = 0; i < 4; ++i) boxes.push_back(Box(Vec3(100.0 * (3 - i), 0, 10), Vec3(10, 10, 20)));  // listed east to west
  const std::vector<double> even = {1.0, 1.0};
  const auto halves = ShareBoxes(boxes, even, 5.0);
  ASSERT_EQ(halves.size(), 2u);
  ASSERT_EQ(halves[0].size(), 2u);  // the two western boxes, each its own cluster (100 m apart)
  EXPECT_EQ(halves[0][0].boxes, (std::vector<int>{3}));
  EXPECT_EQ(halves[0][1].boxes, (std::vector<int>{2}));
  const std::vector<double> one_to_three = {1.0, 3.0};
  const auto uneven = ShareBoxes(boxes, one_to_three, 5.0);
  EXPECT_EQ(uneven[0].size(), 1u);
  EXPECT_EQ(uneven[1].size(), 3u);
  // More explorers than boxes: the last ones get none.
  const std::vector<double> five(5, 1.0);
  const auto many = ShareBoxes(std::vector<OrientedBox>(boxes.begin(), boxes.begin() + 2), five, 5.0);
  std::size_t given = 0;
  for (const auto& share : many) given += share.size();
  EXPECT_EQ(given, 2u);
}

TEST(CoverageMapping, TheOrbitIsAClosedLoopOutsideTheFootprintPerLayer) {
  BoxCluster c;
  c.boxes = {0};
  c.min_m = Vec3(0, 0, 0);
  c.max_m = Vec3(20, 10, 50);
  const auto route = OrbitRoute(c, 12.0, 25.0, 4.0, Vec3(40, 30, 0));
  // Layers at 12.5 and 37.5 m and the top one at 56 m: 9 points each (the loop closes).
  ASSERT_EQ(route.size(), 27u);
  EXPECT_NEAR(route[0].z(), 12.5, 1e-12);
  EXPECT_NEAR(route[9].z(), 37.5, 1e-12);
  EXPECT_NEAR(route[18].z(), 56.0, 1e-12);
  EXPECT_EQ(route[0], Vec3(32, 22, 12.5));  // the corner nearest (40, 30)
  EXPECT_EQ(route[8], route[0]);
  for (const Vec3& p : route) {
    const double outside_x = std::max(-p.x(), p.x() - 20.0);
    const double outside_y = std::max(-p.y(), p.y() - 10.0);
    EXPECT_NEAR(std::max(outside_x, outside_y), 12.0, 1e-12);  // on the grown footprint's edge
  }
}

}  // namespace
}  // namespace si::coverage
