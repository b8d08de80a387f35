#include "map/map_update.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace si::map {
namespace {

// A 100 x 100 x 50 m global map ([-50, 50]^2 x [-5, 45]) keeps the tests small.
VoxelMapConfig SmallConfig() {
  VoxelMapConfig config;
  config.global_min_W_m = Vec3(-50, -50, -5);
  config.global_max_W_m = Vec3(50, 50, 45);
  return config;
}

OrientedBox Box(const Vec3& center_m, const Vec3& size_m, double yaw_deg) {
  OrientedBox box;
  box.center_m = center_m;
  box.size_m = size_m;
  box.R_world_box = RotationZ(DegToRad(yaw_deg));
  return box;
}

// Two buildings and the boxes around them: a 20 x 10 x 30 m block (box yawed 0) and a 12 m cube
// tower (box yawed 30 deg).
const OrientedBox kBlockBox = Box(Vec3(10, 0, 15), Vec3(24, 14, 34), 0);
const OrientedBox kTowerBox = Box(Vec3(-25, 20, 10), Vec3(16, 16, 20), 30);

// A fake lidar scan from `origin`: points on the two buildings' faces within 25 m of it, at a spacing
// that depends on the scan so that every scan adds something new, plus two returns off the vehicle.
std::vector<Vec3> Scan(const Vec3& origin, int scan) {
  std::vector<Vec3> points;
  const double step_m = 0.9 + 0.13 * scan;
  const auto face = [&](const Vec3& corner, const Vec3& u, const Vec3& v, double u_len_m, double v_len_m) {
    for (double a = 0.0; a <= u_len_m; a += step_m) {
      for (double b = 0.0; b <= v_len_m; b += step_m) {
        const Vec3 p = corner + a * u + b * v;
        if ((p - origin).norm() < 25.0) points.push_back(p);
      }
    }
  };
  const Vec3 ex(1, 0, 0), ey(0, 1, 0), ez(0, 0, 1);
  face(Vec3(0, -5, 0), ex, ez, 20, 30);   // block, -y face
  face(Vec3(0, 5, 0), ex, ez, 20, 30);    // block, +y face
  face(Vec3(0, -5, 0), ey, ez, 10, 30);   // block, -x face
  face(Vec3(0, -5, 30), ex, ey, 20, 10);  // block roof
  const Mat3 R = RotationZ(DegToRad(30));
  const Vec3 tower_corner = Vec3(-25, 20, 0) - R * Vec3(6, 6, 0);
  face(tower_corner, R * ex, ez, 12, 12);
  face(tower_corner, R * ey, ez, 12, 12);
  points.push_back(origin + Vec3(0.5, 0, 0));   // the vehicle's own arm
  points.push_back(origin + Vec3(0, -1.5, 1));  // its propeller
  return points;
}

std::vector<Vec3> Trajectory() {
  std::vector<Vec3> positions;
  for (int i = 0; i < 12; ++i) {
    const double angle = 2.0 * kPi * i / 12.0;
    positions.push_back(Vec3(-5 + 20 * std::cos(angle), 10 + 20 * std::sin(angle), 8 + i));
  }
  return positions;
}

MapSet TeamMaps() {
  MapSet maps(SmallConfig());
  EXPECT_EQ(maps.AddSubmap(kBlockBox, false), 1);
  EXPECT_EQ(maps.AddSubmap(kTowerBox, true), 2);
  return maps;
}

void ExpectSameMaps(const MapSet& a, const MapSet& b) {
  ASSERT_EQ(a.MapCount(), b.MapCount());
  for (std::uint16_t id = 0; id < a.MapCount(); ++id) {
    EXPECT_EQ(a.map(id).OccupiedVoxels(), b.map(id).OccupiedVoxels()) << "map " << id;
    EXPECT_EQ(a.map(id).InterestingVoxels(), b.map(id).InterestingVoxels()) << "map " << id;
    EXPECT_EQ(a.map(id).SeenVoxels(), b.map(id).SeenVoxels()) << "map " << id;
  }
}

TEST(MapSetTest, APointGoesIntoEveryMapThatContainsIt) {
  MapSet maps(SmallConfig());
  const std::uint16_t block = maps.AddSubmap(kBlockBox, false);
  EXPECT_EQ(maps.MapCount(), 2u);
  const Vec3 own(-40, -40, 20);
  const std::vector<Vec3> points = {
      Vec3(10, -5, 10),    // on the block: in the global map and the block's submap
      Vec3(40, 40, 10),    // global map only
      Vec3(70, 0, 10),     // outside both
      Vec3(-40, -39, 20),  // 1 m from the vehicle
  };
  std::vector<MapVoxel> changed;
  const ScanInsertStats stats = maps.InsertScan(points, own, {}, &changed);
  EXPECT_EQ(stats.points_near_vehicles, 1u);
  EXPECT_EQ(stats.points_outside, 1u);
  EXPECT_EQ(stats.newly_occupied, 3u);
  // Global (-5 .. 45 m in z, corner (-50, -50, -5)): (10, -5, 10) -> (24, 18, 6); (40, 40, 10) -> (36, 36, 6).
  // Block submap: principal z; corner (10, 0, 15) - (15, 10, 20) = (-5, -10, -5): (10, -5, 10) -> (6, 2, 6).
  const std::vector<MapVoxel> expected = {{kGlobalMapId, {24, 18, 6}}, {block, {6, 2, 6}}, {kGlobalMapId, {36, 36, 6}}};
  EXPECT_EQ(changed, expected);
  EXPECT_TRUE(maps.submap(block).map().IsOccupied({6, 2, 6}));
  EXPECT_EQ(&maps.map(block), &maps.submap(block).map());
  EXPECT_THROW(static_cast<void>(maps.submap(2)), std::logic_error);
  EXPECT_THROW(static_cast<void>(maps.submap(0)), std::logic_error);
}

TEST(MapUpdateTest, EncodedSizeIsHeaderSevenBytesASectionAndSixAVoxel) {
  MapUpdate update;
  EXPECT_EQ(update.EncodedSizeBytes(), 10u);
  update.sections = {{0, VoxelEvent::kOccupied, {{1, 2, 3}, {4, 5, 6}}}, {2, VoxelEvent::kSeenFree, {{7, 8, 9}}}};
  EXPECT_EQ(update.VoxelCount(), 3u);
  EXPECT_EQ(update.EncodedSizeBytes(), 10u + 2u * 7u + 3u * 6u);
  EXPECT_EQ(kMapUpdateAckBytes, 4u);
}

TEST(MapShareTrackerTest, SendsOnlyWhatWasNotAcknowledged) {
  MapShareTracker tracker;
  EXPECT_FALSE(tracker.MakeUpdate("p1").has_value());
  const std::vector<MapVoxel> first = {{0, {1, 1, 1}}, {1, {2, 2, 2}}, {0, {3, 3, 3}}};
  tracker.Record(first);
  EXPECT_EQ(tracker.LogSize(), 3u);

  const auto update = tracker.MakeUpdate("p1");
  ASSERT_TRUE(update.has_value());
  EXPECT_EQ(update->begin_entry, 0u);
  EXPECT_EQ(update->end_entry, 3u);
  // Grouped by map id, log order within a map.
  const std::vector<MapUpdateSection> sections = {{0, VoxelEvent::kOccupied, {{1, 1, 1}, {3, 3, 3}}},
                                                  {1, VoxelEvent::kOccupied, {{2, 2, 2}}}};
  EXPECT_EQ(update->sections, sections);

  // Not acknowledged yet: the same update again.
  EXPECT_EQ(tracker.MakeUpdate("p1"), update);
  tracker.Acknowledge("p1", 3);
  EXPECT_FALSE(tracker.MakeUpdate("p1").has_value());
  // Another follower is independent.
  EXPECT_EQ(tracker.Acknowledged("p2"), 0u);
  EXPECT_EQ(tracker.MakeUpdate("p2")->VoxelCount(), 3u);

  const std::vector<MapVoxel> second = {{2, {4, 4, 4}}};
  tracker.Record(second);
  const auto next = tracker.MakeUpdate("p1");
  ASSERT_TRUE(next.has_value());
  EXPECT_EQ(next->begin_entry, 3u);
  EXPECT_EQ(next->end_entry, 4u);
  EXPECT_EQ(next->sections, (std::vector<MapUpdateSection>{{2, VoxelEvent::kOccupied, {{4, 4, 4}}}}));

  // A seen-free event of a voxel already logged as occupied is a separate entry and section.
  const std::vector<MapVoxel> third = {{2, {4, 4, 4}, VoxelEvent::kSeenFree}, {0, {5, 5, 5}, VoxelEvent::kSeenFree}};
  tracker.Record(third);
  EXPECT_EQ(tracker.MakeUpdate("p1")->sections,
            (std::vector<MapUpdateSection>{{0, VoxelEvent::kSeenFree, {{5, 5, 5}}},
                                           {2, VoxelEvent::kOccupied, {{4, 4, 4}}},
                                           {2, VoxelEvent::kSeenFree, {{4, 4, 4}}}}));
  // An older acknowledgement (a late message) does not move it back.
  tracker.Acknowledge("p1", 1);
  EXPECT_EQ(tracker.Acknowledged("p1"), 3u);
  EXPECT_THROW(tracker.Acknowledge("p1", 7), std::logic_error);  // the log has 6 entries
}

// The explorer maps while flying a circle, carves the free space of its scans in the block's submap,
// and shares with its follower every third scan; the follower ends with exactly the explorer's
// occupied, interesting and seen voxels, and no voxel event is sent twice.
TEST(MapSharingTest, FollowerConvergesToTheExplorersMapInRounds) {
  MapSet explorer = TeamMaps();
  MapSet follower = TeamMaps();
  MapShareTracker tracker;
  std::uint32_t follower_ack = 0;
  std::size_t voxels_sent = 0;
  std::size_t bytes_sent = 0;
  int rounds = 0;
  const std::vector<Vec3> positions = Trajectory();
  for (int scan = 0; scan < static_cast<int>(positions.size()); ++scan) {
    std::vector<MapVoxel> changed;
    const std::vector<Vec3> points = Scan(positions[static_cast<std::size_t>(scan)], scan);
    const ScanInsertStats stats = explorer.InsertScan(points, positions[static_cast<std::size_t>(scan)], {}, &changed);
    EXPECT_GE(stats.points_near_vehicles, 2u);  // its own returns, and the walls it flies through
    const std::size_t carved = explorer.CarveScan(points, positions[static_cast<std::size_t>(scan)], 1, &changed);
    EXPECT_EQ(carved, static_cast<std::size_t>(std::count_if(changed.begin(), changed.end(), [](const MapVoxel& e) {
                return e.event == VoxelEvent::kSeenFree;
              })));
    tracker.Record(changed);
    if (scan % 3 != 2) continue;

    const auto update = tracker.MakeUpdate("photographer");
    ASSERT_TRUE(update.has_value());
    EXPECT_EQ(update->begin_entry, follower_ack);  // only what is new since the last round
    ASSERT_TRUE(update->Apply(follower));
    follower_ack = update->end_entry;
    tracker.Acknowledge("photographer", follower_ack);
    voxels_sent += update->VoxelCount();
    bytes_sent += update->EncodedSizeBytes();
    ++rounds;
  }
  EXPECT_EQ(rounds, 4);
  EXPECT_EQ(voxels_sent, tracker.LogSize());
  EXPECT_LE(bytes_sent, 4 * (kMapUpdateHeaderBytes + 4 * kMapUpdateSectionHeaderBytes) + 6 * voxels_sent);
  // Every map received something; only the block's submap was carved.
  for (std::uint16_t id = 0; id < explorer.MapCount(); ++id) {
    EXPECT_GT(explorer.map(id).InterestingVoxels().size(), 0u) << "map " << id;
    EXPECT_EQ(explorer.map(id).SeenVoxels().empty(), id != 1) << "map " << id;
  }
  ExpectSameMaps(explorer, follower);
}

TEST(MapSharingTest, ALostUpdateIsSentAgain) {
  MapSet explorer = TeamMaps();
  MapSet follower = TeamMaps();
  MapShareTracker tracker;
  const std::vector<Vec3> positions = Trajectory();
  std::vector<MapVoxel> changed;
  static_cast<void>(explorer.InsertScan(Scan(positions[0], 0), positions[0], {}, &changed));
  tracker.Record(changed);
  const auto lost = tracker.MakeUpdate("p");  // the link broke: never delivered, never acknowledged
  ASSERT_TRUE(lost.has_value());

  changed.clear();
  static_cast<void>(explorer.InsertScan(Scan(positions[1], 1), positions[1], {}, &changed));
  tracker.Record(changed);
  const auto resent = tracker.MakeUpdate("p");
  ASSERT_TRUE(resent.has_value());
  EXPECT_EQ(resent->begin_entry, 0u);
  EXPECT_EQ(resent->VoxelCount(), tracker.LogSize());
  ASSERT_TRUE(resent->Apply(follower));
  ExpectSameMaps(explorer, follower);
  // Applying it twice changes nothing.
  ASSERT_TRUE(resent->Apply(follower));
  ExpectSameMaps(explorer, follower);
}

TEST(MapSharingTest, AFollowerWithoutTheSubmapYetDoesNotAcknowledge) {
  MapSet explorer = TeamMaps();
  MapSet follower(SmallConfig());  // has not heard the task area yet
  MapShareTracker tracker;
  const std::vector<Vec3> positions = Trajectory();
  std::vector<MapVoxel> changed;
  static_cast<void>(explorer.InsertScan(Scan(positions[3], 3), positions[3], {}, &changed));
  tracker.Record(changed);
  const auto update = tracker.MakeUpdate("p");
  ASSERT_TRUE(update.has_value());
  ASSERT_GE(update->sections.size(), 2u);
  EXPECT_FALSE(update->Apply(follower));  // the global section is applied, the submap ones are not
  EXPECT_EQ(follower.global().OccupiedVoxels(), explorer.global().OccupiedVoxels());

  // Once it has the boxes, the next (unacknowledged, so complete) update brings it level.
  follower.AddSubmap(kBlockBox, false);
  follower.AddSubmap(kTowerBox, true);
  const auto again = tracker.MakeUpdate("p");
  ASSERT_TRUE(again.has_value());
  ASSERT_TRUE(again->Apply(follower));
  tracker.Acknowledge("p", again->end_entry);
  ExpectSameMaps(explorer, follower);
}

TEST(MapSharingTest, MismatchedMapConfigsAreAProgrammerError) {
  MapSet follower(SmallConfig());
  MapUpdate update;
  update.end_entry = 1;
  update.sections = {{kGlobalMapId, VoxelEvent::kOccupied, {{100, 0, 0}}}};  // the global map is 40 voxels long
  EXPECT_THROW(static_cast<void>(update.Apply(follower)), std::logic_error);
}

}  // namespace
}  // namespace si::map
