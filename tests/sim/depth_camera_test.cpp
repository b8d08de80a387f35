#include "sim/depth_camera.h"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace si::sim
