#include "sim/vehicle.h"

#include <algorithm>
#include <cmath>

namespace si::sim {
namespace {

// docs/caric-rules.md §4. A setpoint component below this norm counts as "not given".
constexpr double kZeroSetpoint = 0.01;
constexpr double kHorizontalAccelerationLimit_mps2 = 10.0;
constexpr double kMinThrust_g = 0.3;  // the vertical thrust acceleration, gravity included, in g
constexpr double kMaxThrust_g = 2.0;
constexpr double kPositionIntegralLimit_m = 10.0;  // per axis, on the sum of per-tick errors

constexpr double kYawGain_per_s = 2.0;
constexpr double kYawIntegralGain_per_s = 0.02;
// The yaw error sum is not clamped in CARIC's description; ±10 rad keeps its term (0.02·Σ) at most
// 0.2 rad/s, like the position integral's ±10 bound.
constexpr double kYawIntegralLimit_rad = 10.0;
constexpr double kMaxYawRate_rps = DegToRad(90.0);

// First-order response of the actual roll and pitch to the commanded ones.
constexpr double kAttitudeTimeConstant_s = 0.05;

// The body origin of a vehicle resting on the ground: CARIC spawns at z = 0.1 (docs/caric-rules.md
// §3), and a vehicle is airborne only above that height.
constexpr double kRestingHeight_m = 0.1;

}  // namespace

VehicleDynamics::VehicleDynamics(const VehicleModel& model) : model_(model) {}

void VehicleDynamics::Control(const Setpoint* setpoint, const VehicleState& state, ControllerState& controller) const {
  const bool all_zero = setpoint != nullptr && setpoint->position_m.norm() < kZeroSetpoint &&
                        setpoint->velocity_mps.norm() < kZeroSetpoint &&
                        setpoint->acceleration_mps2.norm() < kZeroSetpoint;
  const bool hold = setpoint == nullptr || all_zero;
  if (hold && !controller.holding) controller.hold_position_m = state.position_m;
  controller.holding = hold;

  // The reference and which terms are on. A hold is a position setpoint at the hold position.
  Vec3 p_ref = Vec3::Zero();
  Vec3 v_ref = Vec3::Zero();
  Vec3 a_ref = Vec3::Zero();
  bool position_on = true;
  bool velocity_on = true;
  if (hold) {
    p_ref = controller.hold_position_m;
  } else {
    p_ref = setpoint->position_m;
    v_ref = setpoint->velocity_mps;
    a_ref = setpoint->acceleration_mps2;
    position_on = p_ref.norm() >= kZeroSetpoint;
    velocity_on = position_on || v_ref.norm() >= kZeroSetpoint;
  }

  const Vec3 omega(model_.omega_xy, model_.omega_xy, model_.omega_z);
  const Vec3 zeta(model_.zeta_xy, model_.zeta_xy, model_.zeta_z);
  Vec3 a_cmd = a_ref;
  if (position_on) {
    const Vec3 position_error = p_ref - state.position_m;
    // Summed once per controller tick (not multiplied by the period), as CARIC describes it.
    controller.position_error_integral = (controller.position_error_integral + position_error)
                                             .cwiseMax(Vec3::Constant(-kPositionIntegralLimit_m))
                                             .cwiseMin(Vec3::Constant(kPositionIntegralLimit_m));
    a_cmd += omega.cwiseProduct(omega).cwiseProduct(position_error) +
             model_.k_integral.cwiseProduct(controller.position_error_integral);
  } else {
    // Without a position reference the position error has no meaning: a stale sum must not kick in
    // when a position setpoint comes back.
    controller.position_error_integral.setZero();
  }
  if (velocity_on) a_cmd += 2.0 * zeta.cwiseProduct(omega).cwiseProduct(v_ref - state.velocity_mps);

  // Clamps in CARIC's order: horizontal per axis, vertical thrust (gravity included), then the tilt of
  // the thrust vector by scaling its horizontal part down.
  Vec3 thrust(std::clamp(a_cmd.x(), -kHorizontalAccelerationLimit_mps2, kHorizontalAccelerationLimit_mps2),
              std::clamp(a_cmd.y(), -kHorizontalAccelerationLimit_mps2, kHorizontalAccelerationLimit_mps2),
              std::clamp(a_cmd.z() + kGravity_mps2, kMinThrust_g * kGravity_mps2, kMaxThrust_g * kGravity_mps2));
  const double horizontal = std::hypot(thrust.x(), thrust.y());
  const double max_horizontal = thrust.z() * std::tan(DegToRad(model_.max_tilt_deg));
  if (horizontal > max_horizontal) {
    const double scale = max_horizontal / horizontal;
    thrust.x() *= scale;
    thrust.y() *= scale;
  }
  controller.commanded_acceleration_mps2 = thrust;

  // Yaw: without a command, hold the current heading (zero rate, and the error sum is dropped so that
  // it does not keep turning the vehicle); otherwise track the setpoint's yaw, also during a hold.
  if (setpoint == nullptr) {
    controller.yaw_error_integral = 0.0;
    controller.commanded_yaw_rate_rps = 0.0;
    return;
  }
  const double yaw_error = WrapAngle(setpoint->yaw_rad - state.yaw_rad);
  controller.yaw_error_integral =
      std::clamp(controller.yaw_error_integral + yaw_error, -kYawIntegralLimit_rad, kYawIntegralLimit_rad);
  controller.commanded_yaw_rate_rps =
      std::clamp(kYawGain_per_s * yaw_error + kYawIntegralGain_per_s * controller.yaw_error_integral, -kMaxYawRate_rps,
                 kMaxYawRate_rps);
}

void VehicleDynamics::Step(double dt_s, bool alive, const ControllerState& controller, VehicleState& state) const {
  const Vec3 gravity(0.0, 0.0, -kGravity_mps2);
  double roll_rate = 0.0;
  double pitch_rate = 0.0;
  double yaw_rate = 0.0;
  Vec3 acceleration = gravity;  // thrust cut: free fall, attitude frozen
  if (alive) {
    const Vec3& thrust = controller.commanded_acceleration_mps2;
    const double thrust_norm = thrust.norm();
    // The roll and pitch that point the body z axis along the commanded thrust at the current yaw:
    // body z = Rz(ψ)·(cos φ sin θ, −sin φ, cos φ cos θ) for R = Rz(ψ)·Ry(θ)·Rx(φ).
    double roll_desired = state.roll_rad;
    double pitch_desired = state.pitch_rad;
    if (thrust_norm > 0.0) {
      const Vec3 t_yaw = RotationZ(-state.yaw_rad) * (thrust / thrust_norm);
      roll_desired = std::atan2(-t_yaw.y(), std::hypot(t_yaw.x(), t_yaw.z()));
      pitch_desired = std::atan2(t_yaw.x(), t_yaw.z());
    }
    // Exact discretisation of the first-order lag, so that any step length is stable.
    const double blend = -std::expm1(-dt_s / kAttitudeTimeConstant_s);
    const double roll = state.roll_rad + blend * (roll_desired - state.roll_rad);
    const double pitch = state.pitch_rad + blend * (pitch_desired - state.pitch_rad);
    roll_rate = (roll - state.roll_rad) / dt_s;
    pitch_rate = (pitch - state.pitch_rad) / dt_s;
    yaw_rate = controller.commanded_yaw_rate_rps;
    state.roll_rad = roll;
    state.pitch_rad = pitch;
    state.yaw_rad = WrapAngle(state.yaw_rad + yaw_rate * dt_s);
    // The thrust magnitude acts along the actual (lagging) body z axis.
    acceleration = thrust_norm * state.R_world_body().col(2) + gravity;
  }

  // Semi-implicit Euler: the new velocity moves the position.
  state.velocity_mps += acceleration * dt_s;
  state.position_m += state.velocity_mps * dt_s;
  state.acceleration_mps2 = acceleration;

  // The ground stops a vehicle that reaches its resting height moving down (or pressing down while at
  // rest): legs on the ground, no sliding.
  if (state.position_m.z() <= kRestingHeight_m && state.velocity_mps.z() <= 0.0) {
    state.position_m.z() = kRestingHeight_m;
    state.velocity_mps.setZero();
    state.acceleration_mps2.setZero();
  }

  // Body angular velocity from the Z-Y-X Euler angle rates over this step:
  // ω_W = ψ'·e_z + Rz(ψ)·θ'·e_y + Rz(ψ)·Ry(θ)·φ'·e_x.
  const Mat3 R_yaw = RotationZ(state.yaw_rad);
  const Mat3 R_yaw_pitch = R_yaw * Eigen::AngleAxisd(state.pitch_rad, Vec3::UnitY()).toRotationMatrix();
  state.angular_velocity_W_rps = yaw_rate * Vec3::UnitZ() + pitch_rate * R_yaw.col(1) + roll_rate * R_yaw_pitch.col(0);
}

}  // namespace si::sim
