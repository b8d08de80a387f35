#include "world/oriented_box.h"

#include <gtest/gtest.h>

namespace si {
namespace {

TEST(OrientedBoxTest, ContainsInItsOwnFrame) {
  OrientedBox box;
  box.center_m = Vec3(10, 0, 5);
  box.size_m = Vec3(4, 2, 10);
  box.R_world_box = RotationZ(DegToRad(90));
  // The box's 4 m side now runs along world y.
  EXPECT_TRUE(box.Contains(Vec3(10, 1.9, 5)));
  EXPECT_FALSE(box.Contains(Vec3(11.9, 0, 5)));
  EXPECT_TRUE(box.Contains(Vec3(10.9, 0, 9.9)));
  EXPECT_TRUE(box.Contains(Vec3(11.05, 0, 5), 0.1));
  EXPECT_NEAR(box.Yaw(), DegToRad(90), 1e-12);
  EXPECT_DOUBLE_EQ(box.Volume(), 80.0);
  for (const Vec3& c : box.Corners()) EXPECT_TRUE(box.Contains(c, 1e-9));
}

TEST(OrientedBoxTest, ValidateRejectsBadBoxes) {
  OrientedBox box;
  EXPECT_TRUE(box.Validate("b").ok());
  box.size_m = Vec3(1, 0, 1);
  auto zero = box.Validate("box 3");
  ASSERT_FALSE(zero.ok());
  EXPECT_NE(zero.error().message.find("box 3: size"), std::string::npos);
  box.size_m = Vec3(1, -2, 1);
  EXPECT_FALSE(box.Validate("b").ok());
  box.size_m = Vec3::Ones();
  box.R_world_box(0, 0) = 2.0;
  EXPECT_FALSE(box.Validate("b").ok());
  box.R_world_box = Mat3::Identity();
  box.center_m.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(box.Validate("b").ok());
}

}  // namespace
}  // namespace si
