#pragma once
// A multirotor as CARIC models it (docs/caric-rules.md §4): a 20 Hz position/velocity/
// acceleration controller on top of a point mass with tilt, stepped at 2.5 ms.

#include "core/math.h"
#include "scenario/scenario.h"

namespace si::sim {

constexpr double kGravity_mps2 = 9.781;

// What a planner asks of its vehicle. A zero position (|p| < 0.01) turns the position term off; a zero
// velocity too turns the velocity term off; all of p, v, a zero holds the current position.
struct Setpoint {
  Vec3 position_m = Vec3::Zero();
  Vec3 velocity_mps = Vec3::Zero();
  Vec3 acceleration_mps2 = Vec3::Zero();
  double yaw_rad = 0.0;

  // "Hold here": still at position_m, facing yaw_rad. Every planner holds with this.
  static Setpoint HoldAt(const Vec3& position_m, double yaw_rad) {
    Setpoint s;
    s.position_m = position_m;
    s.yaw_rad = yaw_rad;
    return s;
  }
};

// The true state of one vehicle in the world frame. R_world_body = Rz(yaw) Ry(pitch) Rx(roll).
struct VehicleState {
  Vec3 position_m = Vec3::Zero();
  Vec3 velocity_mps = Vec3::Zero();
  Vec3 acceleration_mps2 = Vec3::Zero();
  double yaw_rad = 0.0;
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  Vec3 angular_velocity_W_rps = Vec3::Zero();  // of the body, world frame

  [[nodiscard]] Mat3 R_world_body() const { return RotationFromYawPitchRoll(yaw_rad, pitch_rad, roll_rad); }
};

// Controller memory and the last command's effect. One per vehicle.
struct ControllerState {
  Vec3 position_error_integral = Vec3::Zero();  // clamped to ±10 per axis
  double yaw_error_integral = 0.0;
  Vec3 commanded_acceleration_mps2 = Vec3::Zero();  // including gravity compensation: the thrust direction
  double commanded_yaw_rate_rps = 0.0;
  bool holding = false;  // position hold (no command for > 0.1 s, or an all-zero setpoint)
  Vec3 hold_position_m = Vec3::Zero();
};

class VehicleDynamics {
 public:
  explicit VehicleDynamics(const VehicleModel& model);

  // The 20 Hz controller: turns `setpoint` (or a hold when `setpoint` is null) into the commanded
  // thrust acceleration and yaw rate stored in `controller`.
  void Control(const Setpoint* setpoint, const VehicleState& state, ControllerState& controller) const;

  // One physics step of dt_s: first-order tilt response toward the commanded thrust direction, then
  // integration of position, velocity and yaw. A dead vehicle (alive = false) falls with thrust cut.
  // Nothing goes below the resting height (body origin at z = 0.1, the spawn height): there it stops.
  void Step(double dt_s, bool alive, const ControllerState& controller, VehicleState& state) const;

  [[nodiscard]] const VehicleModel& model() const { return model_; }

 private:
  VehicleModel model_;
};

}  // namespace si::sim
