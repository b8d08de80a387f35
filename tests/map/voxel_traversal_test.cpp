// The one voxel traversal against a brute-force walk (every voxel whose open cube the segment
// intersects, by the slab test), with and without grid clipping, and its tie and stop rules.

#include "map/voxel_traversal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <set>
#include <vector>

#include "map/segment_voxels.h"

namespace si::map {
namespace {

using testing::SegmentVoxels;

std::vector<VoxelIndex> Walk(const Vec3& a, const Vec3& b, const std::optional<VoxelIndex>& grid = std::nullopt) {
  std::vector<VoxelIndex> out;
  const auto record = [&](const VoxelIndex& v) {
    out.push_back(v);
    return true;
  };
  if (grid) {
    TraverseSegment(a, b, record, *grid);
  } else {
    TraverseSegment(a, b, record);
  }
  return out;
}

void ExpectFaceConnectedAndUnique(const std::vector<VoxelIndex>& walk) {
  const std::set<VoxelIndex> walked(walk.begin(), walk.end());
  EXPECT_EQ(walked.size(), walk.size()) << "a voxel visited twice";
  for (std::size_t i = 1; i < walk.size(); ++i) EXPECT_EQ(ManhattanDistance(walk[i - 1], walk[i]), 1);
}

TEST(VoxelTraversal, AxisAlignedSegmentVisitsEachVoxelOnceFromStartToEnd) {
  const std::vector<VoxelIndex> expected = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  EXPECT_EQ(Walk(Vec3(0.5, 0.5, 0.5), Vec3(3.5, 0.5, 0.5)), expected);
  const std::vector<VoxelIndex> backwards = {{3, 0, 0}, {2, 0, 0}, {1, 0, 0}, {0, 0, 0}};
  EXPECT_EQ(Walk(Vec3(3.5, 0.5, 0.5), Vec3(0.5, 0.5, 0.5)), backwards);
  EXPECT_EQ(Walk(Vec3(0.5, 0.5, 0.5), Vec3(0.7, 0.2, 0.9)), (std::vector<VoxelIndex>{{0, 0, 0}}));
}

TEST(VoxelTraversal, MatchesBruteForceOnRandomSegments) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 12.0);
  for (int k = 0; k < 500; ++k) {
    const Vec3 a(u(rng), u(rng), u(rng));
    const Vec3 b(u(rng), u(rng), u(rng));
    const std::vector<VoxelIndex> walk = Walk(a, b);
    ExpectFaceConnectedAndUnique(walk);
    const std::set<VoxelIndex> walked(walk.begin(), walk.end());
    EXPECT_EQ(walked, SegmentVoxels(a, b, {-4, -4, -4}, {13, 13, 13})) << "segment " << k;
    ASSERT_FALSE(walk.empty());
    EXPECT_EQ(walk.front(), (VoxelIndex{FloorInt(a.x()), FloorInt(a.y()), FloorInt(a.z())}));
    EXPECT_EQ(walk.back(), (VoxelIndex{FloorInt(b.x()), FloorInt(b.y()), FloorInt(b.z())}));
  }
}

TEST(VoxelTraversal, WithAGridWalksOnlyThePartInsideIt) {
  const VoxelIndex grid{6, 5, 4};
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-4.0, 10.0);
  int crossing = 0;
  for (int k = 0; k < 500; ++k) {
    const Vec3 a(u(rng), u(rng), u(rng));
    const Vec3 b(u(rng), u(rng), u(rng));
    const std::vector<VoxelIndex> walk = Walk(a, b, grid);
    ExpectFaceConnectedAndUnique(walk);
    const std::set<VoxelIndex> walked(walk.begin(), walk.end());
    EXPECT_EQ(walked, SegmentVoxels(a, b, {0, 0, 0}, {grid.x - 1, grid.y - 1, grid.z - 1})) << "segment " << k;
    if (!walk.empty()) ++crossing;
  }
  EXPECT_GT(crossing, 100);  // the draw does cross the grid often
  // Along x from far outside to far outside: exactly the row inside.
  EXPECT_EQ(Walk(Vec3(-10.0, 0.5, 0.5), Vec3(20.0, 0.5, 0.5), VoxelIndex{3, 1, 1}),
            (std::vector<VoxelIndex>{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}));
  EXPECT_TRUE(Walk(Vec3(-1.0, -1.0, 0.5), Vec3(-1.0, 9.0, 0.5), VoxelIndex{3, 3, 3}).empty());
}

TEST(VoxelTraversal, ThroughAnEdgeTheEarlierAxisStepsFirst) {
  // From (0.5, 0.5) to (1.5, 1.5) the segment crosses the edge x = y = 1: x steps before y.
  EXPECT_EQ(Walk(Vec3(0.5, 0.5, 0.5), Vec3(1.5, 1.5, 0.5)), (std::vector<VoxelIndex>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}));
  // Through the corner (1, 1, 1): x, then y, then z; the same with a grid.
  const std::vector<VoxelIndex> corner = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}};
  EXPECT_EQ(Walk(Vec3(0.5, 0.5, 0.5), Vec3(1.5, 1.5, 1.5)), corner);
  EXPECT_EQ(Walk(Vec3(0.5, 0.5, 0.5), Vec3(1.5, 1.5, 1.5), VoxelIndex{2, 2, 2}), corner);
}

TEST(VoxelTraversal, AnEndOnAFaceEdgeOrCornerEndsInItsOwnVoxel) {
  // b on a face: voxel 2 is entered exactly at b, and b belongs to it.
  EXPECT_EQ(Walk(Vec3(0.5, 0.5, 0.5), Vec3(2.0, 0.5, 0.5)), (std::vector<VoxelIndex>{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}));
  // b on an edge: the segment touches neither (1, 0) nor (0, 1); b is in (1, 1).
  const std::vector<VoxelIndex> edge = {{0, 0, 0}, {1, 1, 0}};
  EXPECT_EQ(Walk(Vec3(0.5, 0.5, 0.5), Vec3(1.0, 1.0, 0.5)), edge);
  EXPECT_EQ(Walk(Vec3(0.5, 0.5, 0.5), Vec3(1.0, 1.0, 0.5), VoxelIndex{4, 4, 4}), edge);
  // b on a corner, backwards: b = (1, 1, 1) is in (1, 1, 1), where the segment starts.
  EXPECT_EQ(Walk(Vec3(1.5, 1.5, 1.5), Vec3(1.0, 1.0, 1.0)), (std::vector<VoxelIndex>{{1, 1, 1}}));
  // b on the grid's far face lies outside it: the walk ends in the last voxel inside.
  EXPECT_EQ(Walk(Vec3(0.5, 0.5, 0.5), Vec3(2.0, 0.5, 0.5), VoxelIndex{2, 1, 1}),
            (std::vector<VoxelIndex>{{0, 0, 0}, {1, 0, 0}}));
}

TEST(VoxelTraversal, FarEndsAreBoundedAndDoNotOverflow) {
  // Corner to corner of the accepted range: billions of voxels; the walk stops at 2^24.
  int calls = 0;
  const int visited = TraverseSegment(Vec3(-5e8, -5e8, -5e8), Vec3(5e8, 5e8, 5e8), [&](const VoxelIndex&) {
    ++calls;
    return true;
  });
  EXPECT_EQ(visited, 1 << 24);
  EXPECT_EQ(calls, 1 << 24);
}

TEST(VoxelTraversal, StopsWhenTheVisitSaysSoAndCountsWhatItVisited) {
  int calls = 0;
  const int visited = TraverseSegment(Vec3(0.5, 0.5, 0.5), Vec3(9.5, 0.5, 0.5), [&](const VoxelIndex& v) {
    ++calls;
    return v.x < 3;
  });
  EXPECT_EQ(calls, 4);
  EXPECT_EQ(visited, 4);
}

TEST(VoxelTraversal, NonFiniteOrFarEndsWalkNothing) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(Walk(Vec3(0.5, 0.5, 0.5), Vec3(nan, 0.0, 0.0)).empty());
  EXPECT_TRUE(Walk(Vec3(inf, 0.5, 0.5), Vec3(0.5, 0.5, 0.5), VoxelIndex{4, 4, 4}).empty());
  EXPECT_TRUE(Walk(Vec3(0.5, 0.5, 0.5), Vec3(1e12, 0.5, 0.5)).empty());
  // With a grid, far ends are clipped instead.
  EXPECT_EQ(Walk(Vec3(0.5, 0.5, 0.5), Vec3(1e12, 0.5, 0.5), VoxelIndex{2, 1, 1}).size(), 2u);
}

}  // namespace
}  // namespace si::map
