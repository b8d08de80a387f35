#pragma once
// The camera gimbal (docs/caric-rules.md §6): pitch ±80° (positive looks down), yaw ±90° relative
// to the body heading, rate ≤ 60°/s, updated at 20 Hz, in angle or rate mode.

#include "scenario/scenario.h"

namespace si::sim {

struct GimbalCommand {
  enum class Mode { kAngle, kRate };
  Mode mode = Mode::kAngle;
  double pitch = 0.0;  // rad (angle mode) or rad/s (rate mode)
  double yaw = 0.0;
};

struct GimbalState {
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
  double pitch_rate_rps = 0.0;
  double yaw_rate_rps = 0.0;
};

class Gimbal {
 public:
  explicit Gimbal(const GimbalConfig& config);

  // The 20 Hz update: sets the rates from the command (null = no command for > 0.1 s: hold the angles,
  // rates 0). Angle mode: rate = clamp(gain·(target − current), ±limit); targets clamped to the limits.
  void Update(const GimbalCommand* command, GimbalState& state) const;

  // One physics step: integrates the rates, stopping at the angle limits (rate set to 0 there).
  void Step(double dt_s, GimbalState& state) const;

 private:
  GimbalConfig config_;
};

}  // namespace si::sim
