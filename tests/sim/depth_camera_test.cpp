#include "sim/depth_camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/scoring.h"

namespace si::sim {
namespace {

// A wall facing the camera: the plane x = 3 (two big triangles).
TriangleMesh WallAtX3() {
  TriangleMesh mesh;
  mesh.AddTriangle(Vec3(3, -50, -50), Vec3(3, 50, -50), Vec3(3, 50, 50));
  mesh.AddTriangle(Vec3(3, -50, -50), Vec3(3, 50, 50), Vec3(3, -50, 50));
  return mesh;
}

TEST(DepthCameraTest, FlatWallHasConstantDepthAlongTheAxis) {
  const RayCaster caster(WallAtX3());
  DepthCameraConfig config;
  config.enabled = true;
  config.width_px = 16;
  config.height_px = 12;
  DepthImage image;
  RenderDepth(caster, config, Vec3::Zero(), Mat3::Identity(), 1.5, image);
  ASSERT_EQ(image.depth_m.size(), 16u * 12u);
  // Depth is measured along the optical axis, so a wall perpendicular to it reads 3 m in every pixel
  // (the corner rays, at 40° and 32° off axis, travel farther: 3 / (d.x) m, still within 4.5 m).
  for (float d : image.depth_m) EXPECT_NEAR(d, 3.0f, 1e-4f);
  EXPECT_DOUBLE_EQ(image.time_s, 1.5);
  Vec3 p;
  ASSERT_TRUE(image.PixelPoint_W(0, 0, p));
  EXPECT_NEAR(p.x(), 3.0, 1e-4);
  EXPECT_GT(p.y(), 0.0);  // column 0 is image-left = camera +y
  EXPECT_GT(p.z(), 0.0);  // row 0 is the top
}

TEST(DepthCameraTest, PixelDirectionsSpanTheFieldOfView) {
  DepthImage image;
  image.width_px = 2;
  image.height_px = 2;
  image.hfov_deg = 90.0;
  image.vfov_deg = 60.0;
  // Pixel centres of a 2x2 image sit at half the tangent of the half-angles: tan(45°)/2, tan(30°)/2.
  const Vec3 d = image.PixelDirection_C(0, 1);
  EXPECT_NEAR(-d.y() / d.x(), 0.5, 1e-12);
  EXPECT_NEAR(d.z() / d.x(), std::tan(DegToRad(30.0)) / 2, 1e-12);
  EXPECT_NEAR(d.norm(), 1.0, 1e-12);
}

TEST(DepthCameraTest, BeyondRangeIsInfiniteAndRotationIsApplied) {
  const RayCaster caster(WallAtX3());
  DepthCameraConfig config;
  config.width_px = 4;
  config.height_px = 4;
  config.max_range_m = 2.5;  // the wall at 3 m is out of range
  DepthImage image;
  RenderDepth(caster, config, Vec3::Zero(), Mat3::Identity(), 0.0, image);
  for (float d : image.depth_m) EXPECT_TRUE(std::isinf(d));
  config.max_range_m = 10.0;
  RenderDepth(caster, config, Vec3::Zero(), RotationZ(kPi), 0.0, image);  // looking away from the wall
  for (float d : image.depth_m) EXPECT_TRUE(std::isinf(d));
  EXPECT_FALSE(ValidDepthCamera(DepthCameraConfig{true, 0, 10, 80, 64, 4.5, 10}));
  EXPECT_TRUE(ValidDepthCamera(DepthCameraConfig{}));
}

TEST(DepthCameraTest, BodyMountIgnoresTheGimbalAndTiltsWithTheBody) {
  VehicleState body;
  body.position_m = Vec3(10, 0, 5);
  body.yaw_rad = kPi / 2;     // heading +y
  body.pitch_rad = DegToRad(10.0);  // nose down 10 deg: Ry(+10 deg) turns x toward -z
  GimbalState gimbal;
  gimbal.pitch_rad = DegToRad(45.0);  // the capture camera looks down 45 deg and 30 deg left
  gimbal.yaw_rad = DegToRad(30.0);
  CameraConfig camera;
  camera.mount_B_m = Vec3(0.2, 0, 0);
  const CameraPose fixed = ComputeDepthCameraPose(body, gimbal, camera, DepthMount::kBody);
  // Optical axis R_WB·x = Rz(90)·(cos 10, 0, -sin 10) = (0, cos 10, -sin 10).
  EXPECT_NEAR(fixed.R_world_cam.col(0).x(), 0.0, 1e-12);
  EXPECT_NEAR(fixed.R_world_cam.col(0).y(), std::cos(DegToRad(10.0)), 1e-12);
  EXPECT_NEAR(fixed.R_world_cam.col(0).z(), -std::sin(DegToRad(10.0)), 1e-12);
  // The mount point: 0.2 m along that axis from the body's centre.
  EXPECT_NEAR((fixed.position_W_m - (body.position_m + 0.2 * fixed.R_world_cam.col(0))).norm(), 0.0, 1e-12);
  // On the gimbal it is the capture camera: level-stabilised, heading 90 + 30 deg, 45 deg down.
  const CameraPose on_gimbal = ComputeDepthCameraPose(body, gimbal, camera, DepthMount::kGimbal);
  const Vec3 axis = on_gimbal.R_world_cam.col(0);
  EXPECT_NEAR(axis.z(), -std::sin(DegToRad(45.0)), 1e-12);
  EXPECT_NEAR(std::atan2(axis.y(), axis.x()), DegToRad(120.0), 1e-12);
  EXPECT_STREQ(DepthMountName(DepthCameraConfig{}.mount), "body");
}

}  // namespace
}  // namespace si::sim
