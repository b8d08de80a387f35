#include "core/math.h"

#include <gtest/gtest.h>

namespace si {
namespace {

TEST(MathTest, WrapAngle) {
  EXPECT_NEAR(WrapAngle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(WrapAngle(-3 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(WrapAngle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(0.3), 0.3, 1e-15);
}

TEST(MathTest, YawPitchRollIsIntrinsicZYX) {
  // Yaw 90° then pitch 90° (nose down in the yawed frame): body x points to world -z.
  const Mat3 R = RotationFromYawPitchRoll(kPi / 2, kPi / 2, 0);
  EXPECT_TRUE((R * Vec3::UnitX()).isApprox(Vec3(0, 0, -1), 1e-12));
  EXPECT_TRUE((R * Vec3::UnitY()).isApprox(Vec3(-1, 0, 0), 1e-12));
  EXPECT_TRUE(IsRotation(R));
  EXPECT_NEAR(YawOf(RotationZ(0.7)), 0.7, 1e-12);
  Mat3 not_rotation = Mat3::Identity();
  not_rotation(2, 2) = -1;
  EXPECT_FALSE(IsRotation(not_rotation));
}

}  // namespace
}  // namespace si
