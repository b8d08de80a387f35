// The frontier map's free-space carving (map::TraverseSegment) against a brute-force walk: every voxel
// whose cube the segment intersects (slab test), on random segments.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "map/segment_voxels.h"
#include "peers/frontier_map.h"

namespace si::peers {
namespace {

using map::testing::SegmentVoxels;

TEST(FrontierMapTest, CarveMatchesBruteForceWalk) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.2, 9.8);
  for (int k = 0; k < 100; ++k) {
    FrontierMap map(Vec3(-1.0, -1.0, -1.0), VoxelIndex{10, 10, 10}, 1.0);  // voxel i covers [i - 1, i)
    const Vec3 a(u(rng) - 1.0, u(rng) - 1.0, u(rng) - 1.0);
    const Vec3 b(u(rng) - 1.0, u(rng) - 1.0, u(rng) - 1.0);
    map.CarveRay(a, b, true);
    std::set<VoxelIndex> expected = SegmentVoxels(a + Vec3::Ones(), b + Vec3::Ones());
    const VoxelIndex end = map.IndexOf(b);
    for (int z = 0; z < 10; ++z)
      for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 10; ++x) {
          const VoxelIndex v{x, y, z};
          const VoxelState want =
              v == end ? VoxelState::kOccupied : (expected.contains(v) ? VoxelState::kFree : VoxelState::kUnknown);
          ASSERT_EQ(map.At(v), want) << "segment " << k << " voxel " << x << "," << y << "," << z;
        }
  }
}

TEST(FrontierMapTest, CarvingStopsAtAnOccupiedVoxelAndNeverFreesIt) {
  FrontierMap map(Vec3::Zero(), VoxelIndex{10, 1, 1}, 1.0);
  map.MarkOccupied({5, 0, 0});
  map.CarveRay(Vec3(0.5, 0.5, 0.5), Vec3(8.5, 0.5, 0.5), true);
  for (int x = 0; x < 5; ++x) EXPECT_EQ(map.At({x, 0, 0}), VoxelState::kFree) << x;
  EXPECT_EQ(map.At({5, 0, 0}), VoxelState::kOccupied);
  for (int x = 6; x < 10; ++x) EXPECT_EQ(map.At({x, 0, 0}), VoxelState::kUnknown) << x;
}

TEST(FrontierMapTest, RaysAreClippedToTheGrid) {
  FrontierMap map(Vec3::Zero(), VoxelIndex{4, 1, 1}, 1.0);
  map.CarveRay(Vec3(-10.0, 0.5, 0.5), Vec3(20.0, 0.5, 0.5), false);
  for (int x = 0; x < 4; ++x) EXPECT_EQ(map.At({x, 0, 0}), VoxelState::kFree) << x;
  EXPECT_EQ(map.log().size(), 4u);
}

}  // namespace
}  // namespace si::peers
