// Frontier detection on a hand-made map, clustering and viewpoints.

#include <gtest/gtest.h>

#include "peers/frontier_clusters.h"
#include "peers/frontier_map.h"
#include "peers/viewpoints.h"

namespace si::peers {
namespace {

TEST(FrontierMapTest, FrontierIsUnknownInScopeNextToFree) {
  // A 5 x 5 x 1 slab; the middle column x = 2 is out of scope.
  std::vector<std::uint8_t> scope(25, 1);
  for (int y = 0; y < 5; ++y) scope[static_cast<std::size_t>(y * 5 + 2)] = 0;
  FrontierMap map(Vec3::Zero(), VoxelIndex{5, 5, 1}, 1.0, scope);
  EXPECT_EQ(map.InScopeCount(), 20u);
  map.MarkFree({1, 1, 0});
  // Face neighbours of (1,1): (0,1) (1,0) (1,2) in scope; (2,1) out of scope: not a frontier.
  const std::vector<VoxelIndex> expected = {{1, 0, 0}, {0, 1, 0}, {1, 2, 0}};  // VoxelIndex order: z, y, x
  EXPECT_EQ(map.FrontierVoxels(), expected);
  // An occupied neighbour is no frontier; a diagonal neighbour never was.
  map.MarkOccupied({1, 2, 0});
  EXPECT_FALSE(map.IsFrontier({1, 2, 0}));
  EXPECT_FALSE(map.IsFrontier({0, 0, 0}));
  // Freeing (1,0) makes (0,0) a frontier and (1,0) no longer one.
  map.MarkFree({1, 0, 0});
  const std::vector<VoxelIndex> after = {{0, 0, 0}, {0, 1, 0}};
  EXPECT_EQ(map.FrontierVoxels(), after);
  // Dormant voxels leave the frontier for good.
  map.SetDormant({0, 0, 0});
  EXPECT_EQ(map.FrontierVoxels(), (std::vector<VoxelIndex>{VoxelIndex{0, 1, 0}}));
  map.MarkFree({0, 1, 0});
  EXPECT_FALSE(map.IsFrontier({0, 0, 0}));
}

TEST(FrontierMapTest, OccupiedVoxelsInflateTheirNeighbourhood) {
  FrontierMap map(Vec3::Zero(), VoxelIndex{5, 5, 5}, 1.0);
  map.MarkOccupied({2, 2, 2});
  EXPECT_TRUE(map.NearOccupied({2, 2, 2}));
  EXPECT_TRUE(map.NearOccupied({1, 1, 1}));
  EXPECT_TRUE(map.NearOccupied({3, 2, 1}));
  EXPECT_FALSE(map.NearOccupied({0, 2, 2}));
  EXPECT_FALSE(map.NearOccupied({4, 4, 4}));
}

TEST(FrontierMapTest, GridAroundBoxesHasTheBoxesInScope) {
  OrientedBox box;
  box.center_m = Vec3(10.5, 0.5, 5.5);  // faces between voxel centres (centres sit on whole metres)
  box.size_m = Vec3(4, 2, 10);
  FrontierMapConfig config;
  config.margin_m = 2.0;
  const FrontierMap map({box}, config);
  EXPECT_EQ(map.InScopeCount(), 4u * 2u * 10u);  // voxel centres on half-metres inside a 4 x 2 x 10 box
  EXPECT_TRUE(map.InScope(map.IndexOf(Vec3(10.2, 0.3, 5.0))));
  EXPECT_FALSE(map.InScope(map.IndexOf(Vec3(13.0, 0.0, 5.0))));
  EXPECT_TRUE(map.InBounds(map.IndexOf(Vec3(13.0, 0.0, 5.0))));
}

TEST(FrontierClustersTest, ConnectedGroupsAreClustersAndLargeOnesAreSplit) {
  std::vector<VoxelIndex> frontier;
  // Two separate groups: a 3-voxel diagonal chain (26-connected) and a 10-voxel line.
  frontier.push_back({0, 0, 0});
  frontier.push_back({1, 1, 1});
  frontier.push_back({2, 2, 2});
  for (int x = 0; x < 10; ++x) frontier.push_back({x + 20, 0, 0});
  frontier.push_back({40, 40, 40});  // a lone voxel: dropped (min 3)
  ClusterConfig config;
  config.max_extent_voxels = 6;
  config.min_cluster_voxels = 3;
  const auto clusters = ClusterFrontier(frontier, config);
  ASSERT_EQ(clusters.size(), 3u);
  EXPECT_EQ(clusters[0].voxels.size(), 3u);
  EXPECT_DOUBLE_EQ(clusters[0].centroid_vox.x(), 1.5);
  // The line of 10 splits at its middle into x 20..24 and 25..29.
  EXPECT_EQ(clusters[1].voxels.size(), 5u);
  EXPECT_EQ(clusters[1].min.x, 20);
  EXPECT_EQ(clusters[1].max.x, 24);
  EXPECT_EQ(clusters[2].min.x, 25);
  EXPECT_DOUBLE_EQ(clusters[2].centroid_vox.x(), 27.5);
}

TEST(ViewpointsTest, ViewpointIsInFreeSpaceFacingTheCluster) {
  // A wall of unknown at x >= 10 with known free space before it (x < 10), above the minimum altitude.
  FrontierMap map(Vec3::Zero(), VoxelIndex{20, 20, 20}, 1.0);
  for (int z = 0; z < 20; ++z)
    for (int y = 0; y < 20; ++y)
      for (int x = 0; x < 10; ++x) map.MarkFree({x, y, z});
  const auto clusters = ClusterFrontier(map.FrontierVoxels(), ClusterConfig{6, 3});
  ASSERT_FALSE(clusters.empty());
  ViewpointConfig config;
  config.min_altitude_m = 0.0;
  const auto vp = ChooseViewpoint(map, clusters.front(), config);
  ASSERT_TRUE(vp.has_value());
  EXPECT_LT(vp->position_m.x(), 10.0);
  EXPECT_EQ(map.At(map.IndexOf(vp->position_m)), VoxelState::kFree);
  EXPECT_GT(vp->coverage, 0);
  EXPECT_NEAR(std::cos(vp->yaw_rad), 1.0, 0.15);  // looking at +x, toward the wall
}

}  // namespace
}  // namespace si::peers
