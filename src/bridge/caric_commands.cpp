#include "bridge/caric_commands.h"

#include <cmath>
#include <string>

namespace si::bridge {
namespace {

// |q|^2 may be off by this much (float rounding in a node's conversions) and still count as a rotation.
constexpr double kUnitTolerance = 1e-3;

bool Finite(const Vec3& v) { return v.allFinite(); }

}  // namespace

Expected<double> YawOf(const Quaternion& q) {
  if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) || !std::isfinite(q.w))
    return Error{"the rotation has a non-finite component"};
  const double norm2 = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  if (std::abs(norm2 - 1.0) > kUnitTolerance) {
    return Error{"the rotation is not a unit quaternion (|q|^2 = " + std::to_string(norm2) + ")"};
  }
  // The z-y-x Euler yaw: atan2(2 (w z + x y), 1 - 2 (y^2 + z^2)).
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

Expected<sim::Setpoint> ToSetpoint(const TrajectoryCommand& command) {
  if (command.points.empty()) return Error{"the trajectory has no point"};
  const TrajectoryPoint& p = command.points.front();
  if (!Finite(p.position_m) || !Finite(p.velocity_mps) || !Finite(p.acceleration_mps2))
    return Error{"the trajectory's first point has a non-finite position, velocity or acceleration"};
  const Expected<double> yaw = YawOf(p.rotation);
  if (!yaw) return Error{"the trajectory's first point: " + yaw.error().message};
  sim::Setpoint s;
  s.position_m = p.position_m;
  s.velocity_mps = p.velocity_mps;
  s.acceleration_mps2 = p.acceleration_mps2;
  s.yaw_rad = *yaw;
  return s;
}

Expected<sim::GimbalCommand> ToGimbalCommand(const GimbalTwist& twist) {
  if (!Finite(twist.linear) || !Finite(twist.angular)) return Error{"the gimbal command has a non-finite field"};
  sim::GimbalCommand g;
  if (twist.linear.x() == 1.0) {
    g.mode = sim::GimbalCommand::Mode::kAngle;
    g.pitch = twist.linear.y();
    g.yaw = twist.linear.z();
  } else if (twist.linear.x() == -1.0) {
    g.mode = sim::GimbalCommand::Mode::kRate;
    g.pitch = twist.angular.y();
    g.yaw = twist.angular.z();
  } else {
    return Error{"unknown gimbal mode linear.x = " + std::to_string(twist.linear.x()) + " (1: angles, -1: rates)"};
  }
  return g;
}

}  // namespace si::bridge
