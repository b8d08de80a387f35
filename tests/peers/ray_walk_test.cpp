// The DDA ray walk and the map's free-space carving against a brute-force walk: every voxel whose cube
// the segment intersects (slab test), on random segments.

#include "peers/ray_walk.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "peers/frontier_map.h"

namespace si::peers {
namespace {

// Does segment a..b intersect the open cube (v, v + 1)? (slab test)
bool SegmentHitsVoxel(const Vec3& a, const Vec3& b, const VoxelIndex& v) {
  double t0 = 0.0;
  double t1 = 1.0;
  const Vec3 d = b - a;
  const double lo[3] = {static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)};
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-15) {
      if (a[i] <= lo[i] || a[i] >= lo[i] + 1) return false;
      continue;
    }
    double ta = (lo[i] - a[i]) / d[i];
    double tb = (lo[i] + 1 - a[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 < t1;
}

std::set<VoxelIndex> BruteForce(const Vec3& a, const Vec3& b) {
  std::set<VoxelIndex> out;
  const Vec3 lo = a.cwiseMin(b);
  const Vec3 hi = a.cwiseMax(b);
  for (int z = static_cast<int>(std::floor(lo.z())); z <= static_cast<int>(std::floor(hi.z())); ++z)
    for (int y = static_cast<int>(std::floor(lo.y())); y <= static_cast<int>(std::floor(hi.y())); ++y)
      for (int x = static_cast<int>(std::floor(lo.x())); x <= static_cast<int>(std::floor(hi.x())); ++x)
        if (SegmentHitsVoxel(a, b, {x, y, z})) out.insert({x, y, z});
  return out;
}

TEST(RayWalkTest, AxisAlignedSegmentVisitsEachVoxelOnce) {
  std::vector<VoxelIndex> visited;
  WalkSegment(Vec3(0.5, 0.5, 0.5), Vec3(3.5, 0.5, 0.5), [&](const VoxelIndex& v) {
    visited.push_back(v);
    return true;
  });
  const std::vector<VoxelIndex> expected = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  EXPECT_EQ(visited, expected);
}

TEST(RayWalkTest, MatchesBruteForceOnRandomSegments) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 12.0);
  for (int k = 0; k < 500; ++k) {
    const Vec3 a(u(rng), u(rng), u(rng));
    const Vec3 b(u(rng), u(rng), u(rng));
    std::vector<VoxelIndex> walk;
    WalkSegment(a, b, [&](const VoxelIndex& v) {
      walk.push_back(v);
      return true;
    });
    const std::set<VoxelIndex> walked(walk.begin(), walk.end());
    EXPECT_EQ(walked.size(), walk.size()) << "a voxel visited twice";
    EXPECT_EQ(walked, BruteForce(a, b)) << "segment " << k;
    // Consecutive voxels share a face.
    for (std::size_t i = 1; i < walk.size(); ++i) EXPECT_EQ(map::ManhattanDistance(walk[i - 1], walk[i]), 1);
  }
}

TEST(FrontierMapTest, CarveMatchesBruteForceWalk) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.2, 9.8);
  for (int k = 0; k < 100; ++k) {
    FrontierMap map(Vec3(-1.0, -1.0, -1.0), VoxelIndex{10, 10, 10}, 1.0);  // voxel i covers [i - 1, i)
    const Vec3 a(u(rng) - 1.0, u(rng) - 1.0, u(rng) - 1.0);
    const Vec3 b(u(rng) - 1.0, u(rng) - 1.0, u(rng) - 1.0);
    map.CarveRay(a, b, true);
    std::set<VoxelIndex> expected = BruteForce(a + Vec3::Ones(), b + Vec3::Ones());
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
