// Leaving the spawn (ours, issue 25): the escape map finds the way out from under a canopy through
// space seen free only; a photographer that hears nobody stops waiting but never climbs into space
// nobody has seen; on a random site with a canopy over spawns 1.3 m apart every vehicle leaves, and so
// it does beside a tall wall and on a site with no ground, where open sky is known free only from the
// lidar's silent rays.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "cyclops/cyclops_planner.h"
#include "cyclops/escape_map.h"
#include "mission_util.h"
#include "scenario/builtin/builtin.h"
#include "sim/mission.h"
#include "sim/result_json.h"
#include "strategies/registry.h"

namespace si::cyclops {
namespace {

// A canopy at z = 7.7 over x, y in [-10, 10] x [-6, 6], seen from a lidar at (0, 0, 0.5); the ground
// (z = 0) is also hit around, and nothing else.
EscapeMap CanopyMap() {
  EscapeMap map(Vec3(0, 0, 0.1), 1.0, 15.0, 14.0);
  std::vector<Vec3> points;
  for (double x = -10.0; x <= 10.0; x += 0.5) {
    for (double y = -6.0; y <= 6.0; y += 0.5) points.emplace_back(x, y, 7.7);
  }
  for (double a = 0.0; a < 2 * M_PI; a += 0.02) {  // rays along the ground out to 14 m, and up at 20 deg
    for (double r = 2.0; r <= 14.0; r += 2.0) points.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
    points.emplace_back(Vec3(0, 0, 0.5) + 30.0 * Vec3(std::cos(a), std::sin(a), 0.36));
  }
  map.AddScan(Vec3(0, 0, 0.5), points, 0.4);
  return map;
}

TEST(EscapeMapTest, FindsTheWayOutFromUnderACanopyThroughSeenSpace) {
  const EscapeMap map = CanopyMap();
  const auto free = [&](int v) { return map.State(v) == EscapeMap::kFree; };
  // The exit: 4 m up, out of the canopy's footprint (as an open lattice cell would be).
  const auto exit = [&](int v) {
    const Vec3 c = map.Centre(v);
    return c.z() >= 4.0 && (std::abs(c.x()) > 11.0 || std::abs(c.y()) > 7.0);
  };
  Vec3 p(0, 0, 0.1);
  double highest = p.z();
  for (int i = 0; i < 200 && !exit(*map.VoxelOf(p)); ++i) {
    const auto next = map.NextPoint(p, free, exit, 1);
    ASSERT_TRUE(next.has_value()) << "at " << p.transpose();
    p = *next;
    highest = std::max(highest, p.z());
    ASSERT_EQ(map.State(*map.VoxelOf(p)), EscapeMap::kFree);
  }
  EXPECT_TRUE(exit(*map.VoxelOf(p))) << p.transpose();
  EXPECT_LT(highest, 7.7 - 1.0);  // under the canopy with a voxel's clearance, then out beside it
  // Nothing seen: no way.
  const EscapeMap blank(Vec3(0, 0, 0.1), 1.0, 15.0, 14.0);
  EXPECT_FALSE(blank.NextPoint(
      Vec3(0, 0, 0.1), [&](int v) { return blank.State(v) == EscapeMap::kFree; }, exit, 1));
  // Shared and merged, the map says the same.
  EscapeMap copy(Vec3(0, 0, 0.1), 1.0, 15.0, 14.0);
  copy.Merge(map.Encode());
  EXPECT_EQ(copy.Encode().state, map.Encode().state);
}

// A photographer that hears nobody: its wait for a blocked list ends (bounded), and with nothing seen
// it does not climb.
TEST(EscapeTest, PhotographerHearingNobodyStopsWaitingButNeverClimbsUnseen) {
  CyclopsConfig config;
  CyclopsVehiclePlanner planner(config, "sentosa", sim::NodeRole::kPhotographer);
  const std::vector<sim::RosterEntry> roster = {
      {"gcs", sim::NodeRole::kGcs}, {"jurong", sim::NodeRole::kExplorer}, {"sentosa", sim::NodeRole::kPhotographer}};
  const std::vector<OrientedBox> boxes = {OrientedBox{}};
  std::string status;
  for (int i = 0; i <= 400; ++i) {
    sim::Observation obs;
    obs.time_s = 0.1 * i;
    obs.mission_time_s = obs.time_s;
    obs.time_limit_s = 300.0;
    obs.name = "sentosa";
    obs.role = sim::NodeRole::kPhotographer;
    obs.state.position_m = Vec3(0, 0, 0.1);
    obs.roster = &roster;
    obs.boxes = &boxes;
    const sim::PlannerOutput out = planner.Tick(obs);
    if (!out.status.empty()) status = out.status;
    ASSERT_TRUE(out.setpoint.has_value());
    EXPECT_LT(out.setpoint->velocity_mps.norm(), 1e-9) << "at " << obs.time_s << " s: " << status;
  }
  EXPECT_EQ(status.find("wait"), std::string::npos) << status;  // 40 s: past map_wait_s
}

// A silent ray frees the voxels it crosses inside the map from its start on, but never one a point
// made occupied.
TEST(EscapeMapTest, SilentRaysFreeWhatTheyCrossButNoPoint) {
  EscapeMap map(Vec3(0, 0, 0.5), 1.0, 5.0, 6.0);
  map.AddScan(Vec3(0, 0, 0.5), {Vec3(0.0, 0.0, 4.5)}, 0.0);  // a point straight above at 4 m
  const auto state = [&](const Vec3& p) { return map.State(*map.VoxelOf(p)); };
  ASSERT_EQ(state(Vec3(0, 0, 4.5)), EscapeMap::kOccupied);
  ASSERT_EQ(state(Vec3(3.0, 0, 0.5)), EscapeMap::kUnknown);
  map.AddSilentRay(Vec3(0, 0, 0.5), Vec3(1, 0, 0), 0.9, 50.0);  // along +x
  map.AddSilentRay(Vec3(0, 0, 0.5), Vec3(0, 0, 1), 0.9, 50.0);  // up through the point's voxel
  map.AddSilentRay(Vec3(0, 0, 0.5), Vec3(0, -1, 0), 3.0, 50.0);  // along -y from 3 m on
  EXPECT_EQ(state(Vec3(0, -1.5, 0.5)), EscapeMap::kUnknown);
  EXPECT_EQ(state(Vec3(0, -4.0, 0.5)), EscapeMap::kFree);
  for (double x = 1.0; x <= 5.0; x += 1.0) EXPECT_EQ(state(Vec3(x, 0, 0.5)), EscapeMap::kFree) << x;
  EXPECT_EQ(state(Vec3(-3.0, 0, 0.5)), EscapeMap::kUnknown);
  EXPECT_EQ(state(Vec3(0, 0, 2.5)), EscapeMap::kFree);
  EXPECT_EQ(state(Vec3(0, 0, 4.5)), EscapeMap::kOccupied);
  map.AddSilentRay(Vec3(-40, 0, 0.5), Vec3(0, 1, 0), 0.0, 50.0);  // beside the map: nothing
  EXPECT_EQ(state(Vec3(-3.0, 0, 0.5)), EscapeMap::kUnknown);
}

sim::MissionResult FlyRandom(const std::string& site, double time_limit_s) {
  return testing::FlyBuiltin("cyclops", site, sim::FleetSize{2, 3}, time_limit_s);
}

// random:750: a canopy at 7.7 m over five spawns 1.3 to 3 m apart. Every vehicle left it alone before.
TEST(EscapeMissionTest, EveryVehicleLeavesASpawnUnderACanopy) {
  const auto r = FlyRandom("random:750", 120.0);
  ASSERT_EQ(r.vehicles.size(), 5u);
  for (const auto& v : r.vehicles) {
    EXPECT_TRUE(v.planner_error.empty()) << v.name << ": " << v.planner_error;
    EXPECT_FALSE(v.never_left_spawn()) << v.name;
  }
  EXPECT_TRUE(r.collisions.empty()) << r.collisions.front().vehicle << " / " << r.collisions.front().other;
  EXPECT_EQ(sim::ResultToJson(r, "", false), sim::ResultToJson(FlyRandom("random:750", 120.0), "", false));
}

// random:22: five spawns in a row 4.8 m from a 52 m high wall; cranes: no ground, so open sky never
// returns a point. Before silent rays every vehicle stayed at its spawn on both (the column's lattice
// cell blocked by the wall, or every cell beside the climb unseen). random:7: spawns under a deck; two
// photographers climbed into cells whose only way on was a dead end, each blocking the other's
// neighbours, and hovered there all mission until a stuck drone relaxed its overlay.
TEST(EscapeMissionTest, EveryVehicleLeavesBesideATallWallWithoutGroundAndUnderADeck) {
  for (const std::string site : {"random:22", "cranes", "random:7"}) {
    SCOPED_TRACE(site);
    const auto r = FlyRandom(site, 60.0);
    for (const auto& v : r.vehicles) {
      EXPECT_TRUE(v.planner_error.empty()) << v.name << ": " << v.planner_error;
      EXPECT_FALSE(v.never_left_spawn()) << v.name;
    }
    EXPECT_TRUE(r.collisions.empty());
  }
}

}  // namespace
}  // namespace si::cyclops
