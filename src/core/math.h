#pragma once
// Geometry types and angle helpers shared by every module. Frames follow the CARIC conventions:
// world frame W is z-up, Euler angles are intrinsic Z-Y-X (yaw, pitch, roll).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace si {

using Vec3 = Eigen::Vector3d;
using Vec3f = Eigen::Vector3f;
using Mat3 = Eigen::Matrix3d;

constexpr double kPi = std::numbers::pi;
constexpr double DegToRad(double deg) { return deg * kPi / 180.0; }
constexpr double RadToDeg(double rad) { return rad * 180.0 / kPi; }

// Wraps an angle to (-pi, pi].
double WrapAngle(double angle_rad);

// R = Rz(yaw) * Ry(pitch) * Rx(roll).
Mat3 RotationFromYawPitchRoll(double yaw_rad, double pitch_rad, double roll_rad);
Mat3 RotationZ(double yaw_rad);

// The heading of a rotation's x axis in the xy plane.
double YawOf(const Mat3& R);

// True if R is orthonormal with determinant +1 within `tolerance`.
bool IsRotation(const Mat3& R, double tolerance = 1e-6);

bool AllFinite(const Vec3& v);

}  // namespace si
