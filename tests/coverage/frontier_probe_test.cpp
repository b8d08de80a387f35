// The frontier search of a `coverage` explorer out of views (frontier_probe.h), on the scanned wall of
// the view-planning tests: the goal is flyable, near the box, beside space nobody has seen, no nearer to
// an earlier probe than the visited radius, and probing goal after goal ends.

#include "coverage/frontier_probe.h"

#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "coverage/coverage_map.h"

namespace si::coverage {
namespace {

// A wall x = 20 m, 10 m wide and 10 m high, inside one box, scanned from (5, 0, 8): the rays' pyramid
// is seen free, the space around it is not.
struct ScannedWall {
  CoverageConfig config;
  std::vector<OrientedBox> boxes = {OrientedBox{Vec3(20.5, 0, 8), Vec3(3, 12, 12), Mat3::Identity()}};
  CoverageMap map{config, boxes};
  Vec3 sensor = Vec3(5, 0, 8);
  ScannedWall() {
    std::vector<Vec3> wall;
    for (double y = -4.9; y <= 4.9; y += 0.25) {
      for (double z = 3.1; z <= 12.9; z += 0.25) wall.emplace_back(20.2, y, z);
    }
    map.InsertScan(wall, sensor, sensor, {}, nullptr);
  }
};

bool UnseenTwoAway(const CoverageMap& map, const VoxelIndex& v) {
  const map::VoxelMap& m = map.voxels();
  for (const VoxelIndex& d : map::FaceNeighbours()) {
    const VoxelIndex u{v.x + 2 * d.x, v.y + 2 * d.y, v.z + 2 * d.z};
    if (m.Contains(u) && !m.IsSeen(u) && !m.IsOccupied(u)) return true;
  }
  return false;
}

TEST(FrontierProbe, TheGoalIsAFlyableFrontierNearTheBox) {
  const ScannedWall w;
  const ProbeSearch search;
  const std::optional<ProbeGoal> goal = NextProbeGoal(w.map, w.sensor, {}, search);
  ASSERT_TRUE(goal.has_value());
  const VoxelIndex g = w.map.voxels().IndexOf(goal->position_m);
  EXPECT_TRUE(w.map.Flyable(g));
  EXPECT_TRUE(w.map.NearBox(g));
  EXPECT_TRUE(UnseenTwoAway(w.map, g));
  EXPECT_GE(goal->gain_voxels, search.min_gain_voxels);
  // The search walks voxel to voxel (6-neighbours): never shorter than the straight line.
  EXPECT_GE(goal->path_m, (goal->position_m - w.sensor).norm() - 2.0);
}

TEST(FrontierProbe, EarlierProbesAreKeptAtTheVisitedRadiusAndTheProbesEnd) {
  const ScannedWall w;
  ProbeSearch search;
  std::vector<Vec3> probed;
  int goals = 0;
  for (; goals < 500; ++goals) {
    const std::optional<ProbeGoal> goal = NextProbeGoal(w.map, w.sensor, probed, search);
    if (!goal) break;
    for (const Vec3& p : probed) EXPECT_GE((goal->position_m - p).norm(), search.visited_radius_m);
    probed.push_back(goal->position_m);
  }
  EXPECT_GT(goals, 1);
  EXPECT_LT(goals, 500);  // the frontier is finite: every probe rules out a ball of it
}

TEST(FrontierProbe, NoGoalWhenNothingIsWorthIt) {
  const ScannedWall w;
  ProbeSearch search;
  search.min_gain_voxels = 344;  // more than the 7 x 7 x 7 voxels counted
  EXPECT_FALSE(NextProbeGoal(w.map, w.sensor, {}, search).has_value());
  // Outside the map: no start.
  EXPECT_FALSE(NextProbeGoal(w.map, Vec3(1e4, 0, 8), {}, ProbeSearch{}).has_value());
}

}  // namespace
}  // namespace si::coverage
