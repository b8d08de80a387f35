// The peers' take-off rule (peers/takeoff.h): never up into space the map has not seen free, out from
// under a mapped overhang, clear of a neighbour spawned 1 m away. A kinematic stand-in flies the
// setpoints: position ones at up to 2 m/s, velocity ones as given, yaw at up to 90 deg/s.

#include "peers/takeoff.h"

#include <gtest/gtest.h>

#include <cmath>

namespace si::peers {
namespace {

// 30 x 30 x 12 voxels of 1 m, layer 0 holding the ground (z = 0) at its middle.
FrontierMap Grid() { return FrontierMap(Vec3(0, 0, -0.5), VoxelIndex{30, 30, 12}, 1.0); }

void MarkGround(FrontierMap& map) {
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 30; ++x) map.MarkOccupied({x, y, 0});
}

struct Flight {
  sim::Observation obs;
  void Apply(const sim::Setpoint& s, double dt_s) {
    Vec3& p = obs.state.position_m;
    if (s.position_m.norm() > 1e-9) {
      const Vec3 d = s.position_m - p;
      p += d.norm() > 2.0 * dt_s ? Vec3(d.normalized() * 2.0 * dt_s) : d;
    } else {
      p += s.velocity_mps * dt_s;
    }
    p.z() = std::max(p.z(), 0.1);
    const double turn = std::remainder(s.yaw_rad - obs.state.yaw_rad, 2 * kPi);
    obs.state.yaw_rad = WrapAngle(obs.state.yaw_rad + std::clamp(turn, -0.157, 0.157));
    obs.time_s += dt_s;
  }
};

TEST(TakeoffTest, UnseenColumnAboveIsNotClimbed) {
  // Only the ground is mapped: nothing above the spawn is known free, so it stays in the voxel it stands
  // in (lifted to 0.4 m at most, so that a camera under the body clears the ground), turning.
  FrontierMap map = Grid();
  MarkGround(map);
  Takeoff takeoff(TakeoffParams{});
  Flight f;
  f.obs.state.position_m = Vec3(15.2, 15.4, 0.1);
  for (int tick = 0; tick < 300; ++tick) {
    const auto s = takeoff.Step(map, f.obs, {});
    ASSERT_TRUE(s.has_value());
    EXPECT_LE(s->velocity_mps.z(), 1e-9);
    if (s->position_m.norm() > 1e-9) {
      EXPECT_LE(s->position_m.z(), 0.4 + 1e-9);
    }
    f.Apply(*s, 0.1);
  }
  EXPECT_LE(f.obs.state.position_m.z(), 0.4 + 1e-9);
  EXPECT_FALSE(takeoff.done());
}

// Every voxel known free except the ground and a canopy (z layer 5, x and y in 5..24) over the spawn;
// a neighbour stands 1 m east on the ground.
TEST(TakeoffTest, MappedOverhangIsNotClimbedIntoAndTheNeighbourKeptOff) {
  FrontierMap map = Grid();
  MarkGround(map);
  for (int y = 5; y < 25; ++y)
    for (int x = 5; x < 25; ++x) map.MarkOccupied({x, y, 5});
  for (int z = 1; z < 12; ++z)
    for (int y = 0; y < 30; ++y)
      for (int x = 0; x < 30; ++x) map.MarkFree({x, y, z});
  TakeoffParams params;
  params.altitude_m = 7.0;  // above the canopy: only out from under it
  Takeoff takeoff(params);
  Flight f;
  f.obs.state.position_m = Vec3(15.2, 15.4, 0.1);
  const Vec3 neighbour(16.2, 15.4, 0.1);
  double nearest_m = 1e9;
  int ticks = 0;
  for (; ticks < 2000; ++ticks) {
    const auto s = takeoff.Step(map, f.obs, {neighbour});
    if (!s) break;
    f.Apply(*s, 0.1);
    const Vec3& p = f.obs.state.position_m;
    nearest_m = std::min(nearest_m, (p - neighbour).norm());
    const bool under = p.x() > 4.0 && p.x() < 26.0 && p.y() > 4.0 && p.y() < 26.0;
    if (under) {
      EXPECT_LT(p.z(), 3.6) << "tick " << ticks;  // the canopy's voxels start at z = 4.5
    }
  }
  ASSERT_TRUE(takeoff.done()) << takeoff.Status();
  EXPECT_GE(f.obs.state.position_m.z(), 6.7);
  EXPECT_GT(nearest_m, 0.9);
}

TEST(TakeoffTest, ColumnMappedFreeIsClimbedStraight) {
  FrontierMap map = Grid();
  MarkGround(map);
  for (int z = 1; z < 12; ++z)
    for (int y = 0; y < 30; ++y)
      for (int x = 0; x < 30; ++x) map.MarkFree({x, y, z});
  Takeoff takeoff(TakeoffParams{});
  Flight f;
  f.obs.state.position_m = Vec3(15.5, 15.5, 0.1);
  for (int tick = 0; tick < 200; ++tick) {
    const auto s = takeoff.Step(map, f.obs, {});
    if (!s) break;
    f.Apply(*s, 0.1);
  }
  EXPECT_TRUE(takeoff.done());
  EXPECT_LT((f.obs.state.position_m.head<2>() - Vec3(15.5, 15.5, 0).head<2>()).norm(), 0.2);
}

}  // namespace
}  // namespace si::peers
