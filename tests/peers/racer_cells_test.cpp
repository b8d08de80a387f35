// RACER's cells (assignment, pairwise balance, claims).

#include "peers/racer_cells.h"

#include <gtest/gtest.h>

namespace si::peers {
namespace {

TEST(RacerCellsTest, InitialOwnersAreContiguousEqualRuns) {
  EXPECT_EQ(InitialOwners(6, 3), (std::vector<std::uint16_t>{0, 0, 1, 1, 2, 2}));
  EXPECT_EQ(InitialOwners(5, 2), (std::vector<std::uint16_t>{0, 0, 0, 1, 1}));
}

TEST(RacerCellsTest, BalancePairSplitsWorkInHalfByRelativeDistance) {
  // Four cells on a line at x = 0, 10, 20, 30 with work 1, 1, 1, 1; a at x = 35, b at x = -5: a takes the
  // two cells nearest to it relative to b (30 and 20).
  const std::vector<Vec3> centers = {Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(20, 0, 0), Vec3(30, 0, 0)};
  const std::vector<double> work = {1, 1, 1, 1};
  const auto to_a = BalancePair({0, 1, 2, 3}, centers, work, Vec3(35, 0, 0), Vec3(-5, 0, 0));
  EXPECT_EQ(to_a, (std::vector<bool>{false, false, true, true}));
  // Uneven work: cell 3 alone is half of it.
  const auto uneven = BalancePair({0, 1, 2, 3}, centers, {1, 1, 1, 3}, Vec3(35, 0, 0), Vec3(-5, 0, 0));
  EXPECT_EQ(uneven, (std::vector<bool>{false, false, false, true}));
}

TEST(RacerCellsTest, ClaimsMergeByStampThenInitiator) {
  Ownership own({0, 0, 1});
  EXPECT_FALSE(own.Merge({0, 0, 1, 0}));  // same stamp, same initiator: no change
  EXPECT_TRUE(own.Merge({0, 1, 1, 0}));
  EXPECT_EQ(own.Owner(0), 1);
  EXPECT_TRUE(own.Merge({0, 1, 2, 3}));  // same stamp, higher initiator wins
  EXPECT_EQ(own.Owner(0), 2);
  EXPECT_FALSE(own.Merge({0, 1, 0, 1}));  // same stamp, lower initiator loses
  EXPECT_FALSE(own.Merge({7, 9, 0, 0}));  // no such cell
  EXPECT_EQ(own.MaxStamp(), 1u);
}

TEST(RacerCellsTest, CellGridCoversTheScopeInFiveMetreCells) {
  // 10 x 10 x 5 voxels of 1 m, all in scope: 2 x 2 x 1 cells of 5 m, 125 voxels each.
  FrontierMap map(Vec3::Zero(), VoxelIndex{10, 10, 5}, 1.0);
  const CellGrid cells(map, 5.0);
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_EQ(cells.InScopeVoxels(0), 125);
  EXPECT_EQ(cells.CellOf({7, 2, 0}), 1);
  EXPECT_EQ(cells.CellOf({2, 7, 4}), 2);
  EXPECT_NEAR(cells.Center(3).x(), 7.5, 1e-12);
  // Work: untouched cells count all their voxels; a touched cell only its frontier.
  map.MarkFree({0, 0, 0});
  const auto work = cells.Work(map);
  EXPECT_DOUBLE_EQ(work[0], 3.0);  // (1,0,0), (0,1,0), (0,0,1)
  EXPECT_DOUBLE_EQ(work[1], 125.0);
}

}  // namespace
}  // namespace si::peers
