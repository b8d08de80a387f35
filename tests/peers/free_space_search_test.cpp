// Breadth-first searches over a peer's map (peers/free_space_search.h), on grids worked by hand.

#include "peers/free_space_search.h"

#include <gtest/gtest.h>

namespace si::peers {
namespace {

TEST(FreeSpaceSearchTest, WayOutOfTheClearanceZoneIsTheFewestSteps) {
  // 12 x 5 x 5 grid of 1 m voxels; a wall of occupied voxels at x = 6. With clearance 2 (the bare
  // grid's is 1), "safe" here: no occupied voxel within 2 voxels (Chebyshev).
  FrontierMap map(Vec3::Zero(), VoxelIndex{12, 5, 5}, 1.0);
  for (int y = 0; y < 5; ++y)
    for (int z = 0; z < 5; ++z) map.MarkOccupied({6, y, z});
  const auto not_occupied = [&](const VoxelIndex& v) { return map.At(v) != VoxelState::kOccupied; };
  const auto safe = [&](const VoxelIndex& v) { return std::abs(v.x - 6) > 2; };
  // From x = 5 (next to the wall) the nearest safe voxels are at x = 3: two steps straight back.
  auto path = BreadthFirstPath(map, {5, 2, 2}, not_occupied, safe, 1000);
  ASSERT_TRUE(path.has_value());
  ASSERT_EQ(path->size(), 3u);
  EXPECT_EQ(path->front(), (VoxelIndex{5, 2, 2}));
  EXPECT_EQ(path->back().x, 3);
  // A start already safe is its own way out.
  path = BreadthFirstPath(map, {1, 2, 2}, not_occupied, safe, 1000);
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(path->size(), 1u);
  // Nothing safe within the expansion budget: none.
  EXPECT_FALSE(BreadthFirstPath(
                   map, {5, 2, 2}, not_occupied, [](const VoxelIndex&) { return false; }, 50)
                   .has_value());
  // The wall is not crossed: the safe side beyond it (x >= 9) is unreachable from x = 5.
  EXPECT_FALSE(BreadthFirstPath(
                   map, {5, 2, 2}, not_occupied, [](const VoxelIndex& v) { return v.x >= 9; }, 100000)
                   .has_value());
}

TEST(FreeSpaceSearchTest, NearestReachableStopsWhereTheKnownFreeSpaceEnds) {
  FrontierMap map(Vec3::Zero(), VoxelIndex{20, 3, 3}, 1.0);
  // Known free: x in 0..7 of the middle row only.
  for (int x = 0; x <= 7; ++x) map.MarkFree({x, 1, 1});
  const auto free = [&](const VoxelIndex& v) { return map.At(v) == VoxelState::kFree; };
  const VoxelIndex best = NearestReachable(map, {0, 1, 1}, free, Vec3(15.5, 1.5, 1.5), 1000);
  EXPECT_EQ(best, (VoxelIndex{7, 1, 1}));
  // Voxels it is not eligible for (near a dead end tried before) are passed over: the nearest eligible.
  EXPECT_EQ(
      NearestReachable(map, {0, 1, 1}, free, Vec3(15.5, 1.5, 1.5), 1000, [](const VoxelIndex& v) { return v.x < 5; }),
      (VoxelIndex{4, 1, 1}));
  // The start itself not eligible (a dead end): the eligible voxel nearest the target, even if farther
  // from it than the start.
  EXPECT_EQ(
      NearestReachable(map, {7, 1, 1}, free, Vec3(15.5, 1.5, 1.5), 1000, [](const VoxelIndex& v) { return v.x < 3; }),
      (VoxelIndex{2, 1, 1}));
  // Nothing passable: the start.
  EXPECT_EQ(NearestReachable(
                map, {0, 1, 1}, [](const VoxelIndex&) { return false; }, Vec3(15.5, 1.5, 1.5), 1000),
            (VoxelIndex{0, 1, 1}));
}

}  // namespace
}  // namespace si::peers
