#include "planners/hover.h"

namespace si::planners {

sim::PlannerOutput HoverPlanner::Tick(const sim::Observation& observation) {
  if (!has_target_) {
    target_m_ = observation.state.position_m + Vec3(0, 0, config_.height_above_spawn_m);
    yaw_rad_ = observation.state.yaw_rad;
    has_target_ = true;
  }
  sim::PlannerOutput out;
  sim::Setpoint setpoint;
  setpoint.position_m = target_m_;
  setpoint.yaw_rad = yaw_rad_;
  out.setpoint = setpoint;
  out.gimbal = sim::GimbalCommand{};
  out.status = "hover above the spawn";
  return out;
}

}  // namespace si::planners
