#include "strategies/hover.h"

#include <memory>

namespace si::strategies {

sim::PlannerOutput HoverPlanner::Tick(const sim::Observation& observation) {
  if (!has_target_) {
    target_m_ = observation.state.position_m + Vec3(0, 0, config_.height_above_spawn_m);
    yaw_rad_ = observation.state.yaw_rad;
    has_target_ = true;
  }
  sim::PlannerOutput out;
  out.setpoint = sim::Setpoint::HoldAt(target_m_, yaw_rad_);
  out.gimbal = sim::GimbalCommand{};
  out.status = "hover above the spawn";
  return out;
}

Expected<sim::PlannerFactory> MakeHoverFactory(const std::optional<std::filesystem::path>&) {
  return sim::PlannerFactory([](const sim::RosterEntry& node) -> Expected<std::unique_ptr<sim::Planner>> {
    if (node.role == sim::NodeRole::kGcs) return std::unique_ptr<sim::Planner>(std::make_unique<IdlePlanner>());
    return std::unique_ptr<sim::Planner>(std::make_unique<HoverPlanner>());
  });
}

}  // namespace si::strategies
