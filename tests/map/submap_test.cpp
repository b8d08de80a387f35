#include "map/submap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "map/box_axes.h"

namespace si::map {
namespace {

OrientedBox Box(const Vec3& size_m, const Vec3& center_m = Vec3::Zero(), const Mat3& R = Mat3::Identity()) {
  OrientedBox box;
  box.center_m = center_m;
  box.size_m = size_m;
  box.R_world_box = R;
  return box;
}

void ExpectNear(const Vec3& actual, const Vec3& expected) {
  EXPECT_NEAR((actual - expected).norm(), 0.0, 1e-9)
      << "actual " << actual.transpose() << ", expected " << expected.transpose();
}

// The rotated box of the worked examples: 40 m along its x axis (the principal one), 10 m along y, 20 m
// along z; rotated 90 deg about z, so that its x axis runs along world +y and its y axis along world -x.
OrientedBox RotatedBox() { return Box(Vec3(40, 10, 20), Vec3(10, 20, 30), RotationZ(DegToRad(90))); }

TEST(BoxAxesTest, PrincipalAxisIsTheLongestSideWithTiesZThenXThenY) {
  EXPECT_EQ(PrincipalAxis(Box(Vec3(10, 20, 20))), 2);  // y-z tie -> z
  EXPECT_EQ(PrincipalAxis(Box(Vec3(20, 10, 20))), 2);  // x-z tie -> z
  EXPECT_EQ(PrincipalAxis(Box(Vec3(20, 20, 10))), 0);  // x-y tie -> x
  EXPECT_EQ(PrincipalAxis(Box(Vec3(10, 10, 10))), 2);  // all tied -> z
  EXPECT_EQ(PrincipalAxis(Box(Vec3(5, 30, 10))), 1);
  EXPECT_EQ(PrincipalAxis(Box(Vec3(30, 5, 10))), 0);
  EXPECT_EQ(PrincipalAxis(Box(Vec3(5, 10, 30))), 2);
  // Sizes within the tolerance tie; beyond it, the longer side wins.
  EXPECT_EQ(PrincipalAxis(Box(Vec3(20, 20.0000000001, 10))), 0);
  EXPECT_EQ(PrincipalAxis(Box(Vec3(20, 20.001, 10))), 1);
  // The rule is in the box's own axes, whatever its rotation.
  EXPECT_EQ(PrincipalAxis(RotatedBox()), 0);
}

TEST(BoxAxesTest, EntryExitPairOfARotatedBox) {
  const OrientedBox box = RotatedBox();
  // The box x axis is world +y: the faces perpendicular to it are 20 m either side of the centre in y.
  ExpectNear(PrincipalDirection_W(box, false), Vec3(0, 1, 0));
  const EntryExit forward = EntryExitPair(box, false);
  ExpectNear(forward.entry_W_m, Vec3(10, 0, 30));
  ExpectNear(forward.exit_W_m, Vec3(10, 40, 30));
  const EntryExit backward = EntryExitPair(box, true);
  ExpectNear(PrincipalDirection_W(box, true), Vec3(0, -1, 0));
  ExpectNear(backward.entry_W_m, Vec3(10, 40, 30));
  ExpectNear(backward.exit_W_m, Vec3(10, 0, 30));
  // A tilted box: z principal, its z axis rotated 90 deg about world x onto world -y.
  const OrientedBox tilted = Box(Vec3(4, 6, 8), Vec3(0, 0, 50), RotationFromYawPitchRoll(0, 0, DegToRad(90)));
  const EntryExit t = EntryExitPair(tilted, false);
  ExpectNear(t.entry_W_m, Vec3(0, 4, 50));
  ExpectNear(t.exit_W_m, Vec3(0, -4, 50));
}

// A lighter last (explorer) region: interval floor(layers / (M - 1 + w)). 24 layers, 3 regions, w 0.5:
// floor(24 / 2.5) = 9, so [0, 9), [9, 18) and the explorer's [18, 24); w 1 gives 8 each as above.
TEST(SplitLayersTest, WeightedLastRegion) {
  using R = std::vector<LayerRange>;
  EXPECT_EQ(SplitLayersIntoRegions(24, 3, 0.5), (R{{0, 9}, {9, 18}, {18, 24}}));
  EXPECT_EQ(SplitLayersIntoRegions(24, 3, 1.0), (R{{0, 8}, {8, 16}, {16, 24}}));
  EXPECT_EQ(SplitLayersIntoRegions(24, 2, 0.5), (R{{0, 16}, {16, 24}}));  // floor(24 / 1.5) = 16
  EXPECT_EQ(SplitLayersIntoRegions(7, 1, 0.5), (R{{0, 7}}));              // alone: every layer
  EXPECT_THROW(static_cast<void>(SplitLayersIntoRegions(10, 2, 0.0)), std::logic_error);
  EXPECT_THROW(static_cast<void>(SplitLayersIntoRegions(10, 2, 1.5)), std::logic_error);
}

// Start-delay split by hand. 26 layers, the first flyable is 1, stride 3: stride layers 1, 4, ..., 25
// (nine). Two photographers start after 1 and 2 layer flights, the explorer after 2. Handing out one at
// a time to the earliest finisher (ties: lower index), finish times go [1,2,2] -> p0 [2,2,2] -> p0
// [3,2,2] -> p1 [3,3,2] -> ex [3,3,3] -> p0, p1, ex -> p0, p1: counts 4, 3, 2. Regions: p0 layers
// 1..10 -> [0, 13), p1 13..19 -> [13, 22), the explorer 22, 25 -> [22, 26).
TEST(SplitLayersTest, ByStartDelayBalancesFinishTimes) {
  using R = std::vector<LayerRange>;
  const std::vector<int> one_explorer_two_photographers{1, 2, 2};
  EXPECT_EQ(SplitLayersByStartDelay(26, 1, 3, one_explorer_two_photographers), (R{{0, 13}, {13, 22}, {22, 26}}));
  // One photographer and the explorer both start after one flight: 5 and 4 -> [0, 16), [16, 26).
  const std::vector<int> pair{1, 1};
  EXPECT_EQ(SplitLayersByStartDelay(26, 1, 3, pair), (R{{0, 16}, {16, 26}}));
  // Alone: every layer.
  const std::vector<int> alone{0};
  EXPECT_EQ(SplitLayersByStartDelay(26, 1, 3, alone), (R{{0, 26}}));
  // One stride layer (layer 1 of 4): the first photographer gets it, the others nothing.
  EXPECT_EQ(SplitLayersByStartDelay(4, 1, 3, one_explorer_two_photographers), (R{{0, 4}, {4, 4}, {4, 4}}));
  // No flyable layer at all.
  EXPECT_EQ(SplitLayersByStartDelay(3, 3, 3, pair), (R{{0, 3}, {3, 3}}));
  const std::vector<int> none;
  const std::vector<int> negative{1, -1};
  EXPECT_THROW(static_cast<void>(SplitLayersByStartDelay(26, 1, 3, none)), std::logic_error);
  EXPECT_THROW(static_cast<void>(SplitLayersByStartDelay(26, 1, 3, negative)), std::logic_error);
  EXPECT_THROW(static_cast<void>(SplitLayersByStartDelay(26, 1, 0, pair)), std::logic_error);
}

TEST(SplitLayersTest, ReferenceIntervalWithTheRemainderInTheLastRegion) {
  using R = std::vector<LayerRange>;
  EXPECT_EQ(SplitLayersIntoRegions(10, 3), (R{{0, 3}, {3, 6}, {6, 10}}));
  EXPECT_EQ(SplitLayersIntoRegions(9, 3), (R{{0, 3}, {3, 6}, {6, 9}}));
  EXPECT_EQ(SplitLayersIntoRegions(11, 2), (R{{0, 5}, {5, 11}}));
  EXPECT_EQ(SplitLayersIntoRegions(7, 1), (R{{0, 7}}));
  EXPECT_EQ(SplitLayersIntoRegions(12, 4), (R{{0, 3}, {3, 6}, {6, 9}, {9, 12}}));
  // Fewer layers than members: interval 0, the last region takes everything.
  EXPECT_EQ(SplitLayersIntoRegions(2, 3), (R{{0, 0}, {0, 0}, {0, 2}}));
  EXPECT_EQ(SplitLayersIntoRegions(0, 2), (R{{0, 0}, {0, 0}}));
  EXPECT_THROW(static_cast<void>(SplitLayersIntoRegions(10, 0)), std::logic_error);

  const LayerRange r{3, 6};
  EXPECT_EQ(r.size(), 3);
  EXPECT_TRUE(r.Contains(3));
  EXPECT_TRUE(r.Contains(5));
  EXPECT_FALSE(r.Contains(6));
}

TEST(SubmapTest, FrameDimsAndFaceVoxelsOfARotatedBoxByHand) {
  const Submap submap(RotatedBox(), false, VoxelMapConfig{});
  const VoxelMap& map = submap.map();
  // Map z = box x = world +y; map x = the next box axis (y) = world -x; map y = z cross x = world +z.
  ExpectNear(map.frame().R_world_map.col(0), Vec3(-1, 0, 0));
  ExpectNear(map.frame().R_world_map.col(1), Vec3(0, 0, 1));
  ExpectNear(map.frame().R_world_map.col(2), Vec3(0, 1, 0));
  // 10 m, 20 m, 40 m -> 4, 8, 16 voxels, plus one of padding on each side.
  EXPECT_EQ(map.dims(), (VoxelIndex{6, 10, 18}));
  EXPECT_EQ(submap.LayerCount(), 18);
  // The 15 x 25 x 45 m grid is centred on the box: corner = (10, 20, 30) - (-7.5, 22.5, 12.5).
  ExpectNear(map.frame().p_world_map_m, Vec3(17.5, -2.5, 17.5));

  // Layer 0 is the padding before the entry face (world y in [-2.5, 0)). The face centres lie on voxel
  // corners (even dims): the entry at map (7.5, 12.5, 2.5), the start of layer 1; the exit at map z =
  // 42.5, the start of layer 17 (the padding after the box).
  ExpectNear(submap.entry_exit().entry_W_m, Vec3(10, 0, 30));
  ExpectNear(submap.entry_exit().exit_W_m, Vec3(10, 40, 30));
  ExpectNear(map.ToMap(submap.entry_exit().entry_W_m), Vec3(7.5, 12.5, 2.5));
  ExpectNear(map.ToMap(submap.entry_exit().exit_W_m), Vec3(7.5, 12.5, 42.5));
  // World (9.9, 0.1, 30.1) is map (7.6, 12.6, 2.6).
  EXPECT_EQ(map.IndexOf(Vec3(9.9, 0.1, 30.1)), (VoxelIndex{3, 5, 1}));
  EXPECT_EQ(map.IndexOf(Vec3(9.9, 39.9, 30.1)), (VoxelIndex{3, 5, 16}));
  EXPECT_EQ(map.IndexOf(Vec3(9.9, 40.1, 30.1)), (VoxelIndex{3, 5, 17}));
  EXPECT_EQ(Submap::LayerOf(map.IndexOf(Vec3(10, -1, 30))), 0);
  EXPECT_EQ(Submap::LayerOf(map.IndexOf(Vec3(10, 0.1, 30))), 1);
  // The box is above the ground: nothing occupied yet.
  EXPECT_TRUE(map.OccupiedVoxels().empty());
}

TEST(SubmapTest, ReversedSubmapStartsAtTheOtherFace) {
  const Submap submap(RotatedBox(), true, VoxelMapConfig{});
  const VoxelMap& map = submap.map();
  // Map z = world -y, map x = world -x, map y = z cross x = world -z.
  ExpectNear(map.frame().R_world_map.col(0), Vec3(-1, 0, 0));
  ExpectNear(map.frame().R_world_map.col(1), Vec3(0, 0, -1));
  ExpectNear(map.frame().R_world_map.col(2), Vec3(0, -1, 0));
  EXPECT_EQ(map.dims(), (VoxelIndex{6, 10, 18}));
  ExpectNear(map.frame().p_world_map_m, Vec3(17.5, 42.5, 42.5));
  EXPECT_TRUE(submap.reversed());
  ExpectNear(submap.entry_exit().entry_W_m, Vec3(10, 40, 30));
  ExpectNear(map.ToMap(submap.entry_exit().entry_W_m), Vec3(7.5, 12.5, 2.5));
  ExpectNear(map.ToMap(submap.entry_exit().exit_W_m), Vec3(7.5, 12.5, 42.5));
  // World (10.1, 39.9, 29.9) is map (7.4, 12.6, 2.6).
  EXPECT_EQ(map.IndexOf(Vec3(10.1, 39.9, 29.9)), (VoxelIndex{2, 5, 1}));
}

TEST(SubmapTest, FrameIsARotationForEveryPrincipalAxisAndDirection) {
  const Mat3 R_world_box = RotationFromYawPitchRoll(DegToRad(25), DegToRad(-10), DegToRad(5));
  for (const Vec3& size : {Vec3(30, 10, 5), Vec3(5, 30, 10), Vec3(10, 5, 30)}) {
    for (const bool reversed : {false, true}) {
      const OrientedBox box = Box(size, Vec3(0, 0, 60), R_world_box);
      const GridFrame frame = SubmapGridFrame(box, reversed, VoxelMapConfig{});
      EXPECT_TRUE(IsRotation(frame.R_world_map, 1e-12));
      ExpectNear(frame.R_world_map.col(2), PrincipalDirection_W(box, reversed));
      EXPECT_EQ(frame.dims_voxels.z, 12 + 2);  // the 30 m side
      // Entry and exit face centres lie in layers 1 and LayerCount - 2 for one voxel of padding.
      const Submap submap(box, reversed, VoxelMapConfig{});
      EXPECT_EQ(submap.map().IndexOf(submap.entry_exit().entry_W_m + 0.01 * frame.R_world_map.col(2)).z, 1);
      EXPECT_EQ(submap.map().IndexOf(submap.entry_exit().exit_W_m - 0.01 * frame.R_world_map.col(2)).z, 12);
    }
  }
}

TEST(SubmapTest, PaddingAndRoundingUp) {
  VoxelMapConfig config;
  config.submap_padding_voxels = 2;
  // Principal z (30 m -> 12 voxels); map x = box x (11 m -> 5, rounded up), map y = box y (5 m -> 2);
  // plus 2 on each side.
  const Submap submap(Box(Vec3(11, 5, 30), Vec3(0, 0, 50)), false, config);
  EXPECT_EQ(submap.map().dims(), (VoxelIndex{9, 6, 16}));
}

TEST(SubmapTest, LayersAndRegions) {
  const Submap submap(RotatedBox(), false, VoxelMapConfig{});
  const std::vector<VoxelIndex> layer = submap.VoxelsInLayer(4);
  ASSERT_EQ(layer.size(), 6u * 10u);
  EXPECT_EQ(layer[0], (VoxelIndex{0, 0, 4}));
  EXPECT_EQ(layer[1], (VoxelIndex{1, 0, 4}));
  EXPECT_EQ(layer[6], (VoxelIndex{0, 1, 4}));
  EXPECT_EQ(layer.back(), (VoxelIndex{5, 9, 4}));
  EXPECT_TRUE(std::is_sorted(layer.begin(), layer.end()));
  EXPECT_TRUE(std::all_of(layer.begin(), layer.end(), [](const VoxelIndex& v) { return Submap::LayerOf(v) == 4; }));
  EXPECT_THROW(static_cast<void>(submap.VoxelsInLayer(18)), std::logic_error);
  // 18 layers, a team of 3: [0, 6), [6, 12), [12, 18).
  EXPECT_EQ(submap.Regions(3), (std::vector<LayerRange>{{0, 6}, {6, 12}, {12, 18}}));
}

TEST(SubmapTest, GroundAndPointsInTheSubmapFrame) {
  // A 10 m cube standing on the ground (z in [0, 10]): the padding layer below it is ground.
  Submap submap(Box(Vec3(10, 10, 10), Vec3(0, 0, 5)), false, VoxelMapConfig{});
  const VoxelMap& map = submap.map();
  EXPECT_EQ(map.dims(), (VoxelIndex{6, 6, 6}));
  // Principal axis z (all tied): map z = world z, corner z = 5 - 7.5 = -2.5: layer 0 centred at -1.25.
  const std::vector<VoxelIndex> occupied = map.OccupiedVoxels();
  EXPECT_EQ(occupied, submap.VoxelsInLayer(0));
  // A lidar point just inside the box's +x side: map (12.4, 7.6, 7.6) -> voxel (4, 3, 3).
  std::vector<VoxelIndex> changed;
  EXPECT_TRUE(submap.map().InsertPoint(Vec3(4.9, 0.1, 5.1), &changed));
  EXPECT_EQ(changed, (std::vector<VoxelIndex>{{4, 3, 3}}));
}

}  // namespace
}  // namespace si::map
