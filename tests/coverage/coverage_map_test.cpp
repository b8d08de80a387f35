// Where a coverage vehicle may fly, and the map reaching a follower whole through map::MapUpdate.

#include <gtest/gtest.h>

#include "coverage/coverage_config.h"
#include "coverage/coverage_map.h"

namespace si::coverage {
namespace {

struct World {
  CoverageConfig config;
  std::vector<OrientedBox> boxes = {OrientedBox{Vec3(30, 0, 10), Vec3(10, 10, 20), Mat3::Identity()}};
};

TEST(CoverageMap, UnseenSpaceIsBlockedOnlyNearTheBoxes) {
  World w;
  w.config.unknown_clearance_voxels = 0;  // a single ray's tunnel: its unseen sides are the next test's
  CoverageMap map(w.config, w.boxes);
  const map::VoxelMap& m = map.voxels();
  EXPECT_FALSE(map.Flyable(m.IndexOf(Vec3(23.5, 0.5, 10.5))));  // 1.5 m outside the box: unseen
  EXPECT_TRUE(map.Flyable(m.IndexOf(Vec3(0.5, 0.5, 10.5))));    // 25 m away: free until mapped
  EXPECT_FALSE(map.Flyable(m.IndexOf(Vec3(0.5, 0.5, 1.5))));    // under the minimum altitude
  // A ray from (10, 0, 10) to a wall point inside the box: what it crossed is seen free.
  const std::vector<Vec3> wall = {Vec3(27.5, 0.5, 10.5)};
  map.InsertScan(wall, Vec3(10.2, 0.5, 10.5), Vec3(10.2, 0.5, 10.3), {}, nullptr);
  EXPECT_TRUE(m.IsOccupied(m.IndexOf(wall[0])));
  EXPECT_TRUE(map.Flyable(m.IndexOf(Vec3(22.5, 0.5, 10.5))));   // seen, 5 voxels before the wall
  EXPECT_FALSE(map.Flyable(m.IndexOf(Vec3(25.5, 0.5, 10.5))));  // seen but 2 voxels from the wall
  EXPECT_FALSE(map.Flyable(m.IndexOf(Vec3(25.5, 2.5, 12.5))));  // unseen near the box
  EXPECT_TRUE(map.SegmentFlyable(Vec3(12, 0.5, 10.5), Vec3(23, 0.5, 10.5)));
  EXPECT_FALSE(map.SegmentFlyable(Vec3(12, 0.5, 10.5), Vec3(26, 0.5, 10.5)));
  EXPECT_FALSE(map.SegmentClearOfOccupied(Vec3(20, 0.5, 10.5), Vec3(35, 0.5, 10.5)));  // through the wall
  EXPECT_TRUE(map.SegmentClearOfOccupied(Vec3(20, 0.5, 10.5), Vec3(27.5, 0.5, 10.5)));  // up to it
}

// random:14 (the fleet's spawns under a deck 5 m up): the ground keeps no clearance of its own (the
// minimum altitude keeps vehicles off it), so the layer 2-3 m up stays flyable under a deck at 5-6 m; a
// deck's own clearance still holds.
TEST(CoverageMap, TheGroundKeepsNoClearanceButADeckDoes) {
  World w;
  CoverageMap map(w.config, w.boxes);
  const map::VoxelMap& m = map.voxels();
  const std::vector<Vec3> ground = {Vec3(0.5, 0.5, 0.2)};
  map.InsertScan(ground, Vec3(0.5, 0.5, 2.5), Vec3(0.5, 0.5, 2.3), {}, nullptr);
  ASSERT_TRUE(m.IsOccupied(m.IndexOf(ground[0])));
  EXPECT_TRUE(map.Flyable(m.IndexOf(Vec3(0.5, 0.5, 2.5))));   // two voxels above the ground
  EXPECT_FALSE(map.Flyable(m.IndexOf(Vec3(0.5, 0.5, 1.5))));  // under the minimum altitude
  const std::vector<Vec3> deck = {Vec3(0.5, 0.5, 5.2)};
  map.InsertScan(deck, Vec3(0.5, 0.5, 2.5), Vec3(0.5, 0.5, 2.3), {}, nullptr);
  EXPECT_TRUE(map.Flyable(m.IndexOf(Vec3(0.5, 0.5, 2.5))));   // three voxels under the deck
  EXPECT_FALSE(map.Flyable(m.IndexOf(Vec3(0.5, 0.5, 3.5))));  // two voxels under it
}

// random:7 and random:16 (photographers into sheds and machines outside the boxes that no lidar saw):
// for a vehicle without a lidar only space seen free is flyable, far from the boxes too.
TEST(CoverageMap, WithoutALidarOnlySeenSpaceIsFlyableFarOut) {
  World w;
  CoverageMap map(w.config, w.boxes);
  const map::VoxelMap& m = map.voxels();
  const VoxelIndex far = m.IndexOf(Vec3(0.5, 0.5, 10.5));
  EXPECT_TRUE(map.Flyable(far));  // unseen, 25 m from the box
  map.RequireSeenEverywhere(true);
  EXPECT_FALSE(map.Flyable(far));
  map.MarkSeen(Vec3(0.5, 0.5, 10.5));
  EXPECT_TRUE(map.Flyable(far));
}

// random:3 (a roof under an explorer, mapped only at its edges) and random:661 (clutter by the ground
// nobody mapped): far from the boxes unseen space is flown across and up through, not down into, and
// below far_unseen_floor_m only up through.
TEST(CoverageMap, FarFromTheBoxesUnseenSpaceIsNotDescendedInto) {
  World w;
  CoverageMap map(w.config, w.boxes);
  const map::VoxelMap& m = map.voxels();
  const VoxelIndex high = m.IndexOf(Vec3(0.5, 0.5, 15.5));
  const VoxelIndex below = high + VoxelIndex{0, 0, -1};
  EXPECT_TRUE(map.Flyable(below));
  EXPECT_FALSE(map.StepFlyable(high, below));                                    // down into unseen space
  EXPECT_TRUE(map.StepFlyable(below, high));                                     // up through it
  EXPECT_TRUE(map.StepFlyable(high, high + VoxelIndex{1, 0, 0}));                // across it
  EXPECT_FALSE(map.SegmentFlyable(Vec3(0.5, 0.5, 20.5), Vec3(6.5, 0.5, 10.5)));  // a dive
  EXPECT_TRUE(map.SegmentFlyable(Vec3(0.5, 0.5, 10.5), Vec3(6.5, 0.5, 20.5)));   // a climb
  const VoxelIndex low = m.IndexOf(Vec3(4.5, 0.5, 5.5));
  EXPECT_FALSE(map.StepFlyable(low, low + VoxelIndex{1, 0, 0}));  // across, under the floor
  EXPECT_TRUE(map.StepFlyable(low, low + VoxelIndex{0, 0, 1}));
  // A ray down to the ground from (0.5, 0.5, 20.5): its column is seen free, so it may be descended.
  const std::vector<Vec3> ground = {Vec3(0.5, 0.5, 0.2)};
  map.InsertScan(ground, Vec3(0.5, 0.5, 20.5), Vec3(0.5, 0.5, 20.3), {}, nullptr);
  EXPECT_TRUE(map.StepFlyable(high, below));
  EXPECT_TRUE(map.SegmentFlyable(Vec3(0.5, 0.5, 19.5), Vec3(0.5, 0.5, 4.5)));
  // Switched off: unseen space far out is free, whichever way.
  w.config.far_descent_seen_only = false;
  CoverageMap open(w.config, w.boxes);
  EXPECT_TRUE(open.SegmentFlyable(Vec3(0.5, 0.5, 20.5), Vec3(6.5, 0.5, 5.5)));
}

TEST(CoverageMap, NearTheBoxesSeenSpaceNextToUnseenSpaceIsNotFlyable) {
  World w;
  ASSERT_EQ(w.config.unknown_clearance_voxels, 1);
  CoverageMap map(w.config, w.boxes);
  const map::VoxelMap& m = map.voxels();
  const Vec3 origin(10.2, 0.5, 10.5);
  const Vec3 probe(22.5, 0.5, 10.5);  // 2.5 m outside the box
  map.InsertScan(std::vector<Vec3>{Vec3(27.5, 0.5, 10.5)}, origin, origin, {}, nullptr);
  EXPECT_TRUE(m.IsSeen(m.IndexOf(probe)));
  EXPECT_FALSE(map.Flyable(m.IndexOf(probe)));  // one ray's tunnel: unseen voxels beside it
  // A fan of rays around it sees the neighbourhood: now it is flyable (its explorer's and its
  // follower's counts agree, whichever way the voxels were seen).
  std::vector<Vec3> fan;
  for (double y = -3.5; y <= 4.5; y += 0.5) {
    for (double z = 7.5; z <= 13.5; z += 0.5) fan.emplace_back(27.5, y, z);
  }
  std::vector<map::MapVoxel> events;
  map.InsertScan(fan, origin, origin, {}, &events);
  EXPECT_TRUE(map.Flyable(m.IndexOf(probe)));
  EXPECT_FALSE(map.Flyable(m.IndexOf(Vec3(22.5, 7.5, 10.5))));  // beside the fan: unseen near it
  map::MapShareTracker share;
  share.Record(events);
  CoverageMap follower(w.config, w.boxes);
  follower.MarkSeen(probe);  // seen by the follower itself first: counted once
  ASSERT_TRUE(follower.Apply(*share.MakeUpdate("f")));
  EXPECT_FALSE(follower.Flyable(m.IndexOf(probe)));  // the single ray's voxels were not in this update
  CoverageMap follower2(w.config, w.boxes);
  map::MapShareTracker all;
  std::vector<map::MapVoxel> first;
  CoverageMap explorer(w.config, w.boxes);
  explorer.InsertScan(std::vector<Vec3>{Vec3(27.5, 0.5, 10.5)}, origin, origin, {}, &first);
  explorer.InsertScan(fan, origin, origin, {}, &first);
  all.Record(first);
  follower2.MarkSeen(probe);
  ASSERT_TRUE(follower2.Apply(*all.MakeUpdate("f")));
  for (double x = 21.5; x <= 24.5; x += 1.0) {
    for (double y = -4.5; y <= 5.5; y += 1.0) {
      const VoxelIndex v = m.IndexOf(Vec3(x, y, 10.5));
      EXPECT_EQ(follower2.Flyable(v), explorer.Flyable(v)) << x << " " << y;
    }
  }
}

TEST(CoverageMap, AFollowerThatAppliedTheUpdatesFliesWhereTheExplorerDoes) {
  World w;
  CoverageMap explorer(w.config, w.boxes);
  CoverageMap follower(w.config, w.boxes);
  map::MapShareTracker share;
  std::vector<Vec3> scan;
  for (double y = -4.5; y <= 4.5; y += 0.5) {
    for (double z = 2.5; z <= 18; z += 0.5) scan.emplace_back(25.2, y, z);
  }
  std::vector<map::MapVoxel> events;
  explorer.InsertScan(scan, Vec3(8, 0, 10), Vec3(8, 0, 9.8), {}, &events);
  share.Record(events);
  const auto update = share.MakeUpdate("p1");
  ASSERT_TRUE(update.has_value());
  EXPECT_TRUE(follower.Apply(*update));
  const map::VoxelIndex d = explorer.voxels().dims();
  int differ = 0;
  int flyable_near_box = 0;
  for (int z = 0; z < d.z; ++z) {
    for (int y = 0; y < d.y; ++y) {
      for (int x = 0; x < d.x; ++x) {
        const map::VoxelIndex v{x, y, z};
        differ += explorer.Flyable(v) != follower.Flyable(v) ? 1 : 0;
        flyable_near_box += explorer.NearBox(v) && explorer.Flyable(v) ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(differ, 0);
  EXPECT_GT(flyable_near_box, 50);  // the update did carry seen space near the box
}

TEST(CoverageConfigTest, YamlIsStrictAndChecked) {
  const auto ok = ParseCoverageConfig("transit_speed_mps: 4.5\nclearance_voxels: 3\n", "c.yaml");
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ(ok->transit_speed_mps, 4.5);
  EXPECT_EQ(ok->clearance_voxels, 3);
  const auto unknown = ParseCoverageConfig("transit_speed: 4.5\n", "c.yaml");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("transit_speed"), std::string::npos);
  EXPECT_NE(unknown.error().message.find("c.yaml"), std::string::npos);
  const auto fraction = ParseCoverageConfig("clearance_voxels: 1.5\n", "c.yaml");
  ASSERT_FALSE(fraction.ok());
  CoverageConfig bad;
  bad.mapping_time_share = 1.0;
  EXPECT_FALSE(bad.Validate().ok());
  const auto flags = ParseCoverageConfig("replan_tours: false\nplan_period_s: 0\nmain_view_share: 0\n", "c.yaml");
  ASSERT_TRUE(flags.ok()) << flags.error().message;
  EXPECT_FALSE(flags->replan_tours);
  EXPECT_EQ(flags->plan_period_s, 0.0);
  const auto not_a_bool = ParseCoverageConfig("replan_tours: maybe\n", "c.yaml");
  ASSERT_FALSE(not_a_bool.ok());
  EXPECT_NE(not_a_bool.error().message.find("replan_tours"), std::string::npos) << not_a_bool.error().message;
  const auto too_wide = ParseCoverageConfig("unknown_clearance_voxels: 3\n", "c.yaml");
  ASSERT_TRUE(too_wide.ok());  // read; then refused by Validate, as the strategy's factory does
  const Status refused = too_wide->Validate();
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("unknown_clearance_voxels"), std::string::npos);
  EXPECT_TRUE(CoverageConfig{}.Validate().ok());
}

}  // namespace
}  // namespace si::coverage
