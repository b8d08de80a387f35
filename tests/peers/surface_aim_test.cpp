// The peers' `gimbal: surface` (peers/surface_aim.h) and their config files (peers/peer_config.h).

#include "peers/surface_aim.h"

#include <gtest/gtest.h>

#include <cmath>

#include "peers/peer_config.h"

namespace si::peers {
namespace {

// A bare 20 x 20 x 20 grid of 1 m voxels from the origin, every voxel in scope.
FrontierMap EmptyMap() { return FrontierMap(Vec3::Zero(), VoxelIndex{20, 20, 20}, 1.0); }

TEST(SurfaceAimTest, NearestOccupiedVoxelWithinReachAndRange) {
  FrontierMap map = EmptyMap();
  const Vec3 at(10.5, 10.5, 10.5);  // a voxel centre
  EXPECT_FALSE(NearestSurface(map, at, 0.0, 10.0, {}).has_value());
  map.MarkOccupied({14, 10, 10});  // 4 m ahead (+x)
  map.MarkOccupied({10, 7, 10});   // 3 m to the right (-y), 90 deg off the heading: within the +-90 deg yaw
  map.MarkOccupied({8, 10, 10});   // 2 m behind: out of the gimbal's reach
  auto p = NearestSurface(map, at, 0.0, 10.0, {});
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(*p, Vec3(10.5, 7.5, 10.5));
  // A narrower yaw reach leaves the one ahead; a 3.5 m range leaves nothing.
  p = NearestSurface(map, at, 0.0, 10.0, GimbalReach{80.0, 45.0});
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(*p, Vec3(14.5, 10.5, 10.5));
  EXPECT_FALSE(NearestSurface(map, at, 0.0, 3.5, GimbalReach{80.0, 45.0}).has_value());
  // Heading -x: the one behind is now straight ahead, and the nearest.
  p = NearestSurface(map, at, kPi, 10.0, {});
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(*p, Vec3(8.5, 10.5, 10.5));
}

TEST(SurfaceAimTest, OutOfScopeVoxelsAreNotAimedAt) {
  std::vector<std::uint8_t> scope(20 * 20 * 20, 0);  // nothing in scope (the ground, say)
  FrontierMap map(Vec3::Zero(), VoxelIndex{20, 20, 20}, 1.0, scope);
  map.MarkOccupied({12, 10, 10});
  EXPECT_FALSE(NearestSurface(map, Vec3(10.5, 10.5, 10.5), 0.0, 10.0, {}).has_value());
}

TEST(SurfaceAimTest, GimbalTowardAPointClampedToItsReach) {
  // 3 m ahead and 3 m down: 45 deg down, straight ahead.
  sim::GimbalCommand g = GimbalToward(Vec3(0, 0, 10), 0.0, Vec3(3, 0, 7), {});
  EXPECT_NEAR(g.pitch, kPi / 4, 1e-12);
  EXPECT_NEAR(g.yaw, 0.0, 1e-12);
  // Heading +y (90 deg), target along +x: 90 deg to the right, i.e. gimbal yaw -90 deg.
  g = GimbalToward(Vec3::Zero(), kPi / 2, Vec3(5, 0, 0), {});
  EXPECT_NEAR(g.yaw, -kPi / 2, 1e-12);
  // Behind (heading +x, target -x) and straight below: clamped to 90 deg yaw and 80 deg pitch.
  g = GimbalToward(Vec3::Zero(), 0.0, Vec3(-5, -0.001, 0), {});
  EXPECT_NEAR(std::abs(g.yaw), kPi / 2, 1e-12);
  g = GimbalToward(Vec3::Zero(), 0.0, Vec3(0, 0, -5), {});
  EXPECT_NEAR(g.pitch, DegToRad(80.0), 1e-12);
}

TEST(PeerConfigTest, KeysOverTheBaseAndErrorsNameFileLineAndKey) {
  const FrontierPlannerConfig base = FuelConfig();
  auto c = ParsePeerConfig("gimbal: surface\nsurface_range_m: 6\nclearance_voxels: 3\n", "p.yaml", base);
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->gimbal, GimbalAim::kSurface);
  EXPECT_DOUBLE_EQ(c->surface_range_m, 6.0);
  EXPECT_EQ(c->map.clearance_voxels, 3);
  EXPECT_DOUBLE_EQ(c->viewpoints.sensor_range_m, base.viewpoints.sensor_range_m);  // untouched
  EXPECT_TRUE(ValidatePeerConfig(*c).ok());

  auto bad = ParsePeerConfig("cruise_speed_mps: 2\ngimbal: sky\n", "p.yaml", base);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("p.yaml"), std::string::npos) << bad.error().message;
  EXPECT_NE(bad.error().message.find("line 2"), std::string::npos) << bad.error().message;
  EXPECT_NE(bad.error().message.find("sky"), std::string::npos) << bad.error().message;
  auto unknown = ParsePeerConfig("gimbal_mode: surface\n", "p.yaml", base);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("gimbal_mode"), std::string::npos) << unknown.error().message;

  FrontierPlannerConfig slow = base;
  slow.cruise_speed_mps = 0.0;
  EXPECT_FALSE(ValidatePeerConfig(slow).ok());
  slow = base;
  slow.surface_range_m = 1000.0;  // a cube of 2000^3 voxels searched every half second
  EXPECT_FALSE(ValidatePeerConfig(slow).ok());
  slow = base;
  slow.map.clearance_voxels = 9;
  EXPECT_FALSE(ValidatePeerConfig(slow).ok());
  EXPECT_TRUE(ValidatePeerConfig(base).ok());
  EXPECT_TRUE(ValidatePeerConfig(FuelPlusConfig()).ok());
}

}  // namespace
}  // namespace si::peers
