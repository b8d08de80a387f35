#include "core/math.h"

namespace si {

double WrapAngle(double angle_rad) {
  double a = std::remainder(angle_rad, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

Mat3 RotationZ(double yaw_rad) { return Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ()).toRotationMatrix(); }

Mat3 RotationFromYawPitchRoll(double yaw_rad, double pitch_rad, double roll_rad) {
  return (Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch_rad, Vec3::UnitY()) *
          Eigen::AngleAxisd(roll_rad, Vec3::UnitX()))
      .toRotationMatrix();
}

double YawOf(const Mat3& R) { return std::atan2(R(1, 0), R(0, 0)); }

bool IsRotation(const Mat3& R, double tolerance) {
  if (!R.allFinite()) return false;
  const double orthogonality = (R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff();
  return orthogonality <= tolerance && std::abs(R.determinant() - 1.0) <= tolerance;
}

bool AllFinite(const Vec3& v) { return v.allFinite(); }

}  // namespace si
