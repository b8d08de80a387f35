#include "map/voxel_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace si::map {
namespace {

// A 5 x 5 x 5 axis-aligned grid with its minimum corner at (0, 0, 10): every voxel is above the ground.
GridFrame SmallFrame() {
  GridFrame frame;
  frame.p_world_map_m = Vec3(0, 0, 10);
  frame.dims_voxels = {5, 5, 5};
  return frame;
}

std::vector<VoxelIndex> Sorted(std::vector<VoxelIndex> v) {
  std::sort(v.begin(), v.end());
  return v;
}

TEST(VoxelMapTest, GlobalFrameIsTheReference) {
  const VoxelMapConfig config;
  ASSERT_TRUE(config.Validate().ok());
  const GridFrame frame = GlobalGridFrame(config);
  EXPECT_EQ(frame.dims_voxels, (VoxelIndex{160, 160, 80}));
  EXPECT_EQ(frame.p_world_map_m, Vec3(-200, -200, -100));
  EXPECT_EQ(frame.R_world_map, Mat3::Identity());

  // A side that is not a whole number of voxels is rounded up: 10.1 m -> 5 voxels of 2.5 m.
  VoxelMapConfig odd;
  odd.global_min_W_m = Vec3(0, 0, 0);
  odd.global_max_W_m = Vec3(10.1, 10, 2.5);
  EXPECT_EQ(GlobalGridFrame(odd).dims_voxels, (VoxelIndex{5, 4, 1}));
}

TEST(VoxelMapTest, ValidateRejectsBadConfigs) {
  const auto rejects = [](auto edit) {
    VoxelMapConfig config;
    edit(config);
    const Status status = config.Validate();
    return !status.ok() && status.error().message.starts_with("voxel map config: ");
  };
  EXPECT_TRUE(rejects([](VoxelMapConfig& c) { c.voxel_size_m = 0.0; }));
  EXPECT_TRUE(rejects([](VoxelMapConfig& c) { c.voxel_size_m = std::numeric_limits<double>::quiet_NaN(); }));
  EXPECT_TRUE(rejects([](VoxelMapConfig& c) { c.global_max_W_m.z() = -100.0; }));
  EXPECT_TRUE(rejects([](VoxelMapConfig& c) { c.voxel_size_m = 0.01; }));  // 40,000 voxels along x
  EXPECT_TRUE(rejects([](VoxelMapConfig& c) { c.drone_filter_half_size_m = -1.0; }));
  EXPECT_TRUE(rejects([](VoxelMapConfig& c) { c.submap_padding_voxels = -1; }));
  EXPECT_TRUE(rejects([](VoxelMapConfig& c) { c.hit_margin_m = -0.1; }));
  EXPECT_TRUE(rejects([](VoxelMapConfig& c) { c.hit_margin_m = 1.25; }));  // half a 2.5 m voxel
  EXPECT_TRUE(rejects([](VoxelMapConfig& c) { c.ground_clearance_m = std::numeric_limits<double>::infinity(); }));
}

TEST(VoxelMapTest, IndexAndWorldOfARotatedFrameByHand) {
  // Map x along world +y, map y along world -x; minimum corner at (10, 0, 0).
  GridFrame frame;
  frame.R_world_map = RotationZ(DegToRad(90));
  frame.p_world_map_m = Vec3(10, 0, 0);
  frame.dims_voxels = {4, 3, 2};
  const VoxelMap map(VoxelMapConfig{}, frame);

  // Voxel (1, 0, 0): centre (3.75, 1.25, 1.25) in M -> (10 - 1.25, 3.75, 1.25) in W.
  const Vec3 centre = map.CenterOf({1, 0, 0});
  EXPECT_NEAR(centre.x(), 8.75, 1e-12);
  EXPECT_NEAR(centre.y(), 3.75, 1e-12);
  EXPECT_NEAR(centre.z(), 1.25, 1e-12);
  // (9.9, 0.1, 0.1) is 0.1 m inside the corner along both map x and map y.
  EXPECT_EQ(map.IndexOf(Vec3(9.9, 0.1, 0.1)), (VoxelIndex{0, 0, 0}));
  // (10.1, 0.1, 0.1) lies at map y = -0.1: outside.
  EXPECT_EQ(map.IndexOf(Vec3(10.1, 0.1, 0.1)), (VoxelIndex{0, -1, 0}));
  EXPECT_FALSE(map.Contains(map.IndexOf(Vec3(10.1, 0.1, 0.1))));
  // (3, 9, 4): map (9, 7, 4) -> voxel (3, 2, 1), the last one.
  EXPECT_EQ(map.IndexOf(Vec3(3, 9, 4)), (VoxelIndex{3, 2, 1}));
}

TEST(VoxelMapTest, IndexWorldRoundTripForAGeneralRotation) {
  GridFrame frame;
  frame.R_world_map = RotationFromYawPitchRoll(DegToRad(30), DegToRad(20), DegToRad(10));
  frame.p_world_map_m = Vec3(5, -3, 20);
  frame.dims_voxels = {10, 6, 4};
  const VoxelMap map(VoxelMapConfig{}, frame);
  for (int z = 0; z < 4; ++z) {
    for (int y = 0; y < 6; ++y) {
      for (int x = 0; x < 10; ++x) {
        const VoxelIndex v{x, y, z};
        EXPECT_EQ(map.IndexOf(map.CenterOf(v)), v);
        // A point 1.2 m from the centre along each map axis stays in the voxel (half size 1.25 m).
        EXPECT_EQ(map.IndexOf(map.CenterOf(v) + frame.R_world_map * Vec3(1.2, -1.2, 1.2)), v);
        const Vec3 p_M = map.ToMap(map.CenterOf(v));
        EXPECT_NEAR((map.ToWorld(p_M) - map.CenterOf(v)).norm(), 0.0, 1e-12);
      }
    }
  }
  EXPECT_FALSE(map.Contains({10, 0, 0}));
  EXPECT_FALSE(map.Contains({0, -1, 0}));
  EXPECT_FALSE(map.Contains({0, 0, 4}));
}

TEST(VoxelMapTest, LocateAgreesWithIndexOfEvenOnVoxelBoundaries) {
  GridFrame frame;
  frame.R_world_map = RotationFromYawPitchRoll(DegToRad(-40), DegToRad(5), DegToRad(0));
  frame.p_world_map_m = Vec3(1, 2, 30);
  frame.dims_voxels = {6, 5, 4};
  const VoxelMap map(VoxelMapConfig{}, frame);
  // Points on a lattice of quarter voxels (so many lie on faces, edges and corners), inside and around.
  int inside = 0;
  for (int k = -4; k <= 20; ++k) {
    for (int j = -4; j <= 24; ++j) {
      for (int i = -4; i <= 28; ++i) {
        const Vec3 p = map.ToWorld(Vec3(i, j, k) * 0.625);
        VoxelIndex located;
        const bool found = map.Locate(p, &located);
        EXPECT_EQ(found, map.Contains(map.IndexOf(p)));
        if (found) {
          EXPECT_EQ(located, map.IndexOf(p));
          ++inside;
        }
      }
    }
  }
  EXPECT_GT(inside, 0);
}

TEST(VoxelMapTest, FarAndNonFinitePointsAreOutside) {
  VoxelMap map(VoxelMapConfig{}, SmallFrame());
  EXPECT_FALSE(map.Contains(map.IndexOf(Vec3(1e300, 0, 0))));
  EXPECT_FALSE(map.Contains(map.IndexOf(Vec3(-1e300, 0, 0))));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(map.Contains(map.IndexOf(Vec3(nan, 1, 11))));
  std::vector<VoxelIndex> changed;
  EXPECT_FALSE(map.InsertPoint(Vec3(nan, 1, 11), &changed));
  EXPECT_TRUE(changed.empty());
  EXPECT_THROW(static_cast<void>(map.IsOccupied({5, 0, 0})), std::logic_error);
  EXPECT_FALSE(map.IsFree({5, 0, 0}));
}

// A point of SmallFrame given in voxel coordinates (voxel (i, j, k) covers [i, i+1) x ... ).
Vec3 SmallFramePoint(double x, double y, double z) { return Vec3(2.5 * x, 2.5 * y, 10.0 + 2.5 * z); }

TEST(VoxelMapTest, CarveRayMarksTheCrossedVoxelsButNotTheHit) {
  VoxelMap map(VoxelMapConfig{}, SmallFrame());
  std::vector<VoxelIndex> seen;
  // Along x through voxel centres: (0,0,0) .. (2,0,0) seen, (3,0,0) is the hit.
  EXPECT_EQ(map.CarveRay(SmallFramePoint(0.5, 0.5, 0.5), SmallFramePoint(3.5, 0.5, 0.5), &seen), 3);
  EXPECT_EQ(seen, (std::vector<VoxelIndex>{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}));
  EXPECT_FALSE(map.IsSeen({3, 0, 0}));
  EXPECT_TRUE(map.IsFree({3, 0, 0}));  // carving never changes occupancy

  // A diagonal in the layer z = 2, (0.4, 0.4) to (2.4, 1.4): it crosses x = 1 at t = 0.3, y = 1 at
  // t = 0.6 and x = 2 at t = 0.8, so (0,0) -> (1,0) -> (1,1) -> (2,1), the hit.
  seen.clear();
  EXPECT_EQ(map.CarveRay(SmallFramePoint(0.4, 0.4, 2.5), SmallFramePoint(2.4, 1.4, 2.5), &seen), 3);
  EXPECT_EQ(seen, (std::vector<VoxelIndex>{{0, 0, 2}, {1, 0, 2}, {1, 1, 2}}));

  // Voxels already seen are not reported again.
  seen.clear();
  EXPECT_EQ(map.CarveRay(SmallFramePoint(0.5, 0.5, 0.5), SmallFramePoint(4.5, 0.5, 0.5), &seen), 1);
  EXPECT_EQ(seen, (std::vector<VoxelIndex>{{3, 0, 0}}));
  EXPECT_EQ(map.SeenVoxels().size(), 7u);
}

TEST(VoxelMapTest, CarveRayKeepsOnlyThePartInsideTheMap) {
  VoxelMap map(VoxelMapConfig{}, SmallFrame());
  std::vector<VoxelIndex> seen;
  // From outside (x = -3 voxels) to the hit in voxel (1, 4, 4): only (0, 4, 4) is crossed inside.
  EXPECT_EQ(map.CarveRay(SmallFramePoint(-3.0, 4.5, 4.5), SmallFramePoint(1.5, 4.5, 4.5), &seen), 1);
  EXPECT_EQ(seen, (std::vector<VoxelIndex>{{0, 4, 4}}));
  // A hit beyond the map: every voxel of the row up to the map's end is free.
  seen.clear();
  EXPECT_EQ(map.CarveRay(SmallFramePoint(2.5, 2.5, 4.5), SmallFramePoint(2.5, 2.5, -7.0), &seen), 5);
  EXPECT_EQ(seen, (std::vector<VoxelIndex>{{2, 2, 4}, {2, 2, 3}, {2, 2, 2}, {2, 2, 1}, {2, 2, 0}}));
  // Segments that miss the map, and non-finite ones, mark nothing.
  EXPECT_EQ(map.CarveRay(SmallFramePoint(-1, -1, 0.5), SmallFramePoint(-1, 9, 0.5), nullptr), 0);
  EXPECT_EQ(map.CarveRay(SmallFramePoint(0.5, 0.5, 0.5), Vec3(std::nan(""), 0, 12), nullptr), 0);
  // The hit in the origin's voxel: nothing is crossed.
  EXPECT_EQ(map.CarveRay(SmallFramePoint(3.2, 3.2, 3.2), SmallFramePoint(3.8, 3.1, 3.9), nullptr), 0);
}

TEST(VoxelMapTest, ASeenVoxelStaysOccupiedOnceHit) {
  VoxelMap map(VoxelMapConfig{}, SmallFrame());
  EXPECT_TRUE(map.InsertPoint(SmallFramePoint(2.5, 0.5, 0.5), nullptr));
  // A later ray grazes through the occupied voxel (2, 0, 0) to a hit behind it.
  EXPECT_EQ(map.CarveRay(SmallFramePoint(0.5, 0.5, 0.5), SmallFramePoint(4.5, 0.5, 0.5), nullptr), 4);
  EXPECT_TRUE(map.IsSeen({2, 0, 0}));
  EXPECT_TRUE(map.IsOccupied({2, 0, 0}));
  EXPECT_TRUE(map.MarkSeen({4, 4, 4}));
  EXPECT_FALSE(map.MarkSeen({4, 4, 4}));
  EXPECT_THROW(static_cast<void>(map.MarkSeen({5, 0, 0})), std::logic_error);
}

TEST(VoxelMapTest, OnePointMarksItsVoxelAndItsSixFaceNeighbours) {
  VoxelMap map(VoxelMapConfig{}, SmallFrame());
  EXPECT_TRUE(map.OccupiedVoxels().empty());
  EXPECT_TRUE(map.InterestingVoxels().empty());
  // The centre of voxel (2, 2, 2): 2.5 * 2.5 = 6.25 m from the corner on each axis.
  std::vector<VoxelIndex> changed;
  EXPECT_TRUE(map.InsertPoint(Vec3(6.25, 6.25, 16.25), &changed));
  EXPECT_EQ(changed, (std::vector<VoxelIndex>{{2, 2, 2}}));
  EXPECT_TRUE(map.IsOccupied({2, 2, 2}));
  EXPECT_FALSE(map.IsFree({2, 2, 2}));
  EXPECT_FALSE(map.IsInteresting({2, 2, 2}));
  EXPECT_EQ(map.OccupiedVoxels(), (std::vector<VoxelIndex>{{2, 2, 2}}));
  EXPECT_EQ(map.InterestingVoxels(), Sorted({{3, 2, 2}, {1, 2, 2}, {2, 3, 2}, {2, 1, 2}, {2, 2, 3}, {2, 2, 1}}));

  // A second point in the same voxel changes nothing.
  changed.clear();
  EXPECT_TRUE(map.InsertPoint(Vec3(5.1, 7.4, 15.1), &changed));
  EXPECT_TRUE(changed.empty());
  EXPECT_EQ(map.InterestingVoxels().size(), 6u);
}

// Hit margin 0.5 m on 2.5 m voxels: a point within 0.5 m of a voxel face also marks the voxel across it.
// In SmallFrame, voxel (i, j, k) covers x in [2.5 i, 2.5 i + 2.5), y likewise, z in 10 + [2.5 k, ...).
TEST(VoxelMapTest, HitMarginMarksTheVoxelsAcrossNearFaces) {
  VoxelMapConfig config;
  config.hit_margin_m = 0.5;
  const VoxelMap map(config, SmallFrame());
  std::array<VoxelIndex, 8> out;
  const auto hits = [&](const Vec3& p) {
    const int n = map.HitVoxels(p, out);
    return Sorted(std::vector<VoxelIndex>(out.begin(), out.begin() + n));
  };
  // The centre of (2, 2, 2): 1.25 m from every face, one voxel.
  EXPECT_EQ(hits(Vec3(6.25, 6.25, 16.25)), (std::vector<VoxelIndex>{{2, 2, 2}}));
  // 0.4 m past the x = 5 face (inside voxel x = 2): also x = 1.
  EXPECT_EQ(hits(Vec3(5.4, 6.25, 16.25)), Sorted({{2, 2, 2}, {1, 2, 2}}));
  // 0.6 m past it: beyond the margin.
  EXPECT_EQ(hits(Vec3(5.6, 6.25, 16.25)), (std::vector<VoxelIndex>{{2, 2, 2}}));
  // 0.3 m below the x = 7.5 face and 0.2 m above the y = 5 face: an edge, four voxels.
  EXPECT_EQ(hits(Vec3(7.2, 5.2, 16.25)), Sorted({{2, 2, 2}, {3, 2, 2}, {2, 1, 2}, {3, 1, 2}}));
  // Near a corner: eight voxels.
  EXPECT_EQ(hits(Vec3(7.4, 7.4, 17.4)).size(), 8u);
  // At the map's edge (x = 0.1): the neighbour outside the map is skipped.
  EXPECT_EQ(hits(Vec3(0.1, 6.25, 16.25)), (std::vector<VoxelIndex>{{0, 2, 2}}));
  // Outside the map: nothing, even within the margin of its face.
  EXPECT_TRUE(hits(Vec3(-0.1, 6.25, 16.25)).empty());
  EXPECT_TRUE(hits(Vec3(std::nan(""), 6.25, 16.25)).empty());

  // Without a margin, only the point's voxel.
  const VoxelMap plain(VoxelMapConfig{}, SmallFrame());
  EXPECT_EQ(plain.HitVoxels(Vec3(7.4, 7.4, 17.4), out), 1);
  EXPECT_EQ(out[0], (VoxelIndex{2, 2, 2}));

  // Insertion uses the same voxels.
  VoxelMap m(config, SmallFrame());
  std::vector<VoxelIndex> changed;
  EXPECT_TRUE(m.InsertPoint(Vec3(5.4, 6.25, 16.25), &changed));
  EXPECT_EQ(Sorted(changed), Sorted({{2, 2, 2}, {1, 2, 2}}));
}

TEST(VoxelMapTest, VisitedAndOccupiedNeighboursDoNotBecomeInteresting) {
  VoxelMap map(VoxelMapConfig{}, SmallFrame());
  map.MarkVisited({2, 3, 2});                 // the +y neighbour of (2, 2, 2): a vehicle has been there
  EXPECT_TRUE(map.MarkOccupied({1, 2, 2}));   // the -x neighbour
  EXPECT_FALSE(map.MarkOccupied({1, 2, 2}));  // already occupied
  EXPECT_EQ(map.InterestingVoxels(), Sorted({{0, 2, 2}, {2, 2, 2}, {1, 3, 2}, {1, 1, 2}, {1, 2, 3}, {1, 2, 1}}));

  std::vector<VoxelIndex> changed;
  EXPECT_TRUE(map.InsertPoint(map.CenterOf({2, 2, 2}), &changed));
  EXPECT_EQ(changed, (std::vector<VoxelIndex>{{2, 2, 2}}));
  // (2, 2, 2) is occupied now, so no longer interesting; (2, 3, 2) is visited and (1, 2, 2) occupied.
  EXPECT_EQ(
      map.InterestingVoxels(),
      Sorted({{0, 2, 2}, {1, 3, 2}, {1, 1, 2}, {1, 2, 3}, {1, 2, 1}, {3, 2, 2}, {2, 1, 2}, {2, 2, 3}, {2, 2, 1}}));
  EXPECT_TRUE(map.IsVisited({2, 3, 2}));
  EXPECT_TRUE(map.IsFree({2, 3, 2}));

  // Visiting an interesting voxel makes it uninteresting.
  map.MarkVisited({3, 2, 2});
  EXPECT_FALSE(map.IsInteresting({3, 2, 2}));
  EXPECT_EQ(map.InterestingVoxels().size(), 8u);
}

TEST(VoxelMapTest, NeighboursOutsideTheMapAreSkipped) {
  VoxelMap map(VoxelMapConfig{}, SmallFrame());
  EXPECT_TRUE(map.MarkOccupied({0, 0, 0}));
  EXPECT_EQ(map.InterestingVoxels(), Sorted({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}));
}

TEST(VoxelMapTest, GroundVoxelsAreThoseCentredBelowTheClearance) {
  const VoxelMap global = VoxelMap::Global(VoxelMapConfig{});
  // Voxel z index 40 spans [0, 2.5) m: centred at exactly 1.25 m, not below it, so free.
  const VoxelIndex at_clearance = global.IndexOf(Vec3(0.1, 0.1, 1.25));
  EXPECT_EQ(at_clearance, (VoxelIndex{80, 80, 40}));
  EXPECT_DOUBLE_EQ(global.CenterOf(at_clearance).z(), 1.25);
  EXPECT_FALSE(global.IsOccupied(at_clearance));
  EXPECT_FALSE(global.IsOccupied({80, 80, 41}));  // centred at 3.75 m
  EXPECT_TRUE(global.IsOccupied({80, 80, 39}));   // centred at -1.25 m
  EXPECT_TRUE(global.IsOccupied({0, 159, 0}));
  EXPECT_EQ(global.OccupiedVoxels().size(), 160u * 160u * 40u);
  // Ground does not make anything interesting.
  EXPECT_TRUE(global.InterestingVoxels().empty());

  // With a 4 m clearance the voxel centred at 3.75 m is ground too.
  VoxelMapConfig high;
  high.ground_clearance_m = 4.0;
  EXPECT_TRUE(VoxelMap::Global(high).IsOccupied({80, 80, 41}));
  EXPECT_FALSE(VoxelMap::Global(high).IsOccupied({80, 80, 42}));
}

TEST(VoxelMapTest, GroundUsesWorldHeightInARotatedFrame) {
  // Rx(90 deg): map y runs along world +z. Corner at z = -2: centres at z = -0.75, 1.75, 4.25, 6.75.
  GridFrame frame;
  frame.R_world_map = RotationFromYawPitchRoll(0, 0, DegToRad(90));
  frame.p_world_map_m = Vec3(0, 0, -2.0);
  frame.dims_voxels = {1, 4, 1};
  const VoxelMap map(VoxelMapConfig{}, frame);
  EXPECT_EQ(map.OccupiedVoxels(), (std::vector<VoxelIndex>{{0, 0, 0}}));
}

TEST(VoxelMapTest, APointInAGroundVoxelChangesNothing) {
  VoxelMap global = VoxelMap::Global(VoxelMapConfig{});
  std::vector<VoxelIndex> changed;
  EXPECT_TRUE(global.InsertPoint(Vec3(0.1, 0.1, -0.5), &changed));  // voxel (80, 80, 39), ground
  EXPECT_TRUE(changed.empty());
  EXPECT_FALSE(global.IsInteresting({80, 80, 40}));
  // A point on the ground surface at z = 0 falls in the voxel [0, 2.5) m above it.
  EXPECT_TRUE(global.InsertPoint(Vec3(0.1, 0.1, 0.0), &changed));
  EXPECT_EQ(changed, (std::vector<VoxelIndex>{{80, 80, 40}}));
  EXPECT_TRUE(global.IsInteresting({80, 80, 41}));
  EXPECT_FALSE(global.IsInteresting({80, 80, 39}));  // ground: occupied
}

TEST(VoxelMapTest, DroneFilterDropsPointsNearOwnAndKnownVehicles) {
  GridFrame frame;
  frame.p_world_map_m = Vec3(0, 0, 0);
  frame.dims_voxels = {40, 40, 16};  // [0, 100) x [0, 100) x [0, 40)
  VoxelMap map(VoxelMapConfig{}, frame);
  const Vec3 own(50, 50, 20);
  const std::vector<Vec3> others = {Vec3(80, 50, 20)};
  const std::vector<Vec3> points = {
      Vec3(52.4, 50, 20),    // 2.4 m from own along x: dropped
      Vec3(52.6, 50, 20),    // 2.6 m: kept -> voxel (21, 20, 8)
      Vec3(52, 52, 22),      // 2 m on every axis (3.46 m away): inside the cube, dropped
      Vec3(80, 47.6, 20),    // 2.4 m from the other vehicle: dropped
      Vec3(80, 47.4, 17.4),  // 2.6 m along y: kept -> voxel (32, 18, 6)
      Vec3(150, 50, 20),     // outside the map
  };
  std::vector<VoxelIndex> changed;
  const ScanInsertStats stats = map.InsertScan(points, own, others, &changed);
  EXPECT_EQ(stats.points_near_vehicles, 3u);
  EXPECT_EQ(stats.points_outside, 1u);
  EXPECT_EQ(stats.newly_occupied, 2u);
  EXPECT_EQ(changed, (std::vector<VoxelIndex>{{21, 20, 8}, {32, 18, 6}}));

  // With a sphere, (52, 52, 22) is 3.46 m away and kept; without the neighbour's position its points stay.
  VoxelMapConfig sphere;
  sphere.drone_filter_shape = DroneFilterShape::kSphere;
  EXPECT_FALSE(IsNearVehicle(Vec3(52, 52, 22), own, others, sphere));
  EXPECT_TRUE(IsNearVehicle(Vec3(51.4, 51.4, 21.4), own, others, sphere));  // 2.42 m
  EXPECT_TRUE(IsNearVehicle(Vec3(80, 47.6, 20), own, others, sphere));
  EXPECT_FALSE(IsNearVehicle(Vec3(80, 47.6, 20), own, {}, sphere));
  // Points exactly on the cube's surface are dropped (<=).
  EXPECT_TRUE(IsNearVehicle(Vec3(52.5, 50, 20), own, {}, VoxelMapConfig{}));
}

TEST(VoxelMapTest, InsertScanAppendsInPointOrderAndAcceptsNull) {
  VoxelMap map(VoxelMapConfig{}, SmallFrame());
  const Vec3 far_away(-100, -100, -100);
  const std::vector<Vec3> points = {map.CenterOf({4, 0, 0}), map.CenterOf({0, 4, 0}), map.CenterOf({4, 0, 0})};
  std::vector<VoxelIndex> changed = {{9, 9, 9}};  // appended to, not cleared
  EXPECT_EQ(map.InsertScan(points, far_away, {}, &changed).newly_occupied, 2u);
  EXPECT_EQ(changed, (std::vector<VoxelIndex>{{9, 9, 9}, {4, 0, 0}, {0, 4, 0}}));
  const std::vector<Vec3> more = {map.CenterOf({2, 2, 2})};
  EXPECT_EQ(map.InsertScan(more, far_away, {}, nullptr).newly_occupied, 1u);
  EXPECT_TRUE(map.IsOccupied({2, 2, 2}));
}

Aabb SiteBox(const Vec3& lo, const Vec3& hi) {
  Aabb a;
  a.Extend(lo);
  a.Extend(hi);
  return a;
}

TEST(FitGlobalMapTest, ASiteInsideWithTheMarginLeavesTheMapAsItIs) {
  const VoxelMapConfig config;  // the reference's ±200 / ±200 / ±100 m
  const VoxelMapConfig fitted = FitGlobalMap(config, SiteBox(Vec3(-45, -35, 0), Vec3(97, 31, 60)), 100.0);
  EXPECT_EQ(fitted.global_min_W_m, config.global_min_W_m);
  EXPECT_EQ(fitted.global_max_W_m, config.global_max_W_m);
  EXPECT_EQ(FitGlobalMap(config, Aabb{}, 100.0).global_min_W_m, config.global_min_W_m);  // no boxes
}

TEST(FitGlobalMapTest, AFarSiteMovesTheMapByWholeVoxels) {
  const VoxelMapConfig config;
  // A 40 x 20 m site centred at (1000, -700): 240 x 220 m with the margin, under the map's 400 m, so
  // the length stays and the map is centred on it, on the old lattice of 2.5 m voxels.
  const VoxelMapConfig fitted = FitGlobalMap(config, SiteBox(Vec3(980, -710, 0), Vec3(1020, -690, 30)), 100.0);
  EXPECT_EQ(fitted.global_min_W_m, Vec3(800, -900, -100));
  EXPECT_EQ(fitted.global_max_W_m, Vec3(1200, -500, 100));
  EXPECT_TRUE(fitted.Validate().ok());
  VoxelMap map(fitted, GlobalGridFrame(fitted));
  EXPECT_TRUE(map.Contains(map.IndexOf(Vec3(1000, -700, 10))));
}

TEST(FitGlobalMapTest, ALargeSiteGrowsTheMap) {
  const VoxelMapConfig config;
  // 1 km along x plus 100 m each side: 1200 m, 480 voxels, centred at x = 500; y keeps its 400 m; a
  // 150 m tall site raises the top to two voxels above it on the old lattice: 155 m (z from -100 m:
  // 102 voxels).
  const VoxelMapConfig fitted = FitGlobalMap(config, SiteBox(Vec3(0, -10, 0), Vec3(1000, 10, 150)), 100.0);
  EXPECT_EQ(fitted.global_min_W_m, Vec3(-100, -200, -100));
  EXPECT_EQ(fitted.global_max_W_m, Vec3(1100, 200, 155));
  EXPECT_TRUE(fitted.Validate().ok());
}

}  // namespace
}  // namespace si::map
