#pragma once
// What a CARIC node commands, as plain values, and how it becomes our simulator's commands
// (docs/caric-rules.md §15.1). The ROS adapter copies the message fields in; nothing here
// needs ROS.
//  - /<n>/command/trajectory (trajectory_msgs/MultiDOFJointTrajectory): the first point's
//    transforms[0] (position and the yaw of its rotation), velocities[0].linear and
//    accelerations[0].linear make the setpoint (p, v, a, yaw).
//  - /<n>/command/gimbal (geometry_msgs/Twist): linear.x = 1 angle mode with (linear.y, linear.z) the
//    target (pitch, yaw) in rad; linear.x = -1 rate mode with (angular.y, angular.z) their rates.
// A command that cannot be flown (no point, a non-finite number, an unknown gimbal mode, a rotation
// that is not one) is an error naming what is wrong; the vehicle then keeps its last command, and
// holds once that is older than CARIC's 0.1 s, as the simulator does for any vehicle.

#include <vector>

#include "core/error.h"
#include "core/math.h"
#include "sim/gimbal.h"
#include "sim/vehicle.h"

namespace si::bridge {

// geometry_msgs/Quaternion.
struct Quaternion {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double w = 1.0;
};

struct TrajectoryPoint {
  Vec3 position_m = Vec3::Zero();
  Quaternion rotation;
  Vec3 velocity_mps = Vec3::Zero();
  Vec3 acceleration_mps2 = Vec3::Zero();
};

struct TrajectoryCommand {
  std::vector<TrajectoryPoint> points;  // only the first is flown, as CARIC's controller does
};

struct GimbalTwist {
  Vec3 linear = Vec3::Zero();
  Vec3 angular = Vec3::Zero();
};

// The yaw of a rotation about the world axes (R = Rz(yaw) Ry(pitch) Rx(roll)), from its quaternion.
// An error when a component is not finite or the quaternion is far from unit length.
Expected<double> YawOf(const Quaternion& q);

Expected<sim::Setpoint> ToSetpoint(const TrajectoryCommand& command);
Expected<sim::GimbalCommand> ToGimbalCommand(const GimbalTwist& twist);

}  // namespace si::bridge
