#include "sim/gimbal.h"

#include <algorithm>

#include "core/math.h"

namespace si::sim {
namespace {

// Moves `angle` by `rate`·dt, stopping at ±limit with the rate zeroed there.
void IntegrateAxis(double dt_s, double limit_rad, double& angle_rad, double& rate_rps) {
  angle_rad += rate_rps * dt_s;
  if (angle_rad > limit_rad || angle_rad < -limit_rad) {
    angle_rad = std::clamp(angle_rad, -limit_rad, limit_rad);
    rate_rps = 0.0;
  }
}

}  // namespace

Gimbal::Gimbal(const GimbalConfig& config) : config_(config) {}

void Gimbal::Update(const GimbalCommand* command, GimbalState& state) const {
  if (command == nullptr) {
    state.pitch_rate_rps = 0.0;
    state.yaw_rate_rps = 0.0;
    return;
  }
  const double rate_limit = DegToRad(config_.rate_limit_dps);
  if (command->mode == GimbalCommand::Mode::kRate) {
    state.pitch_rate_rps = std::clamp(command->pitch, -rate_limit, rate_limit);
    state.yaw_rate_rps = std::clamp(command->yaw, -rate_limit, rate_limit);
    return;
  }
  const double pitch_limit = DegToRad(config_.pitch_limit_deg);
  const double yaw_limit = DegToRad(config_.yaw_limit_deg);
  const double pitch_target = std::clamp(command->pitch, -pitch_limit, pitch_limit);
  const double yaw_target = std::clamp(command->yaw, -yaw_limit, yaw_limit);
  state.pitch_rate_rps =
      std::clamp(config_.angle_mode_gain_per_s * (pitch_target - state.pitch_rad), -rate_limit, rate_limit);
  state.yaw_rate_rps =
      std::clamp(config_.angle_mode_gain_per_s * (yaw_target - state.yaw_rad), -rate_limit, rate_limit);
}

void Gimbal::Step(double dt_s, GimbalState& state) const {
  IntegrateAxis(dt_s, DegToRad(config_.pitch_limit_deg), state.pitch_rad, state.pitch_rate_rps);
  IntegrateAxis(dt_s, DegToRad(config_.yaw_limit_deg), state.yaw_rad, state.yaw_rate_rps);
}

}  // namespace si::sim
