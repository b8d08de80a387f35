#include "peers/peer_strategies.h"

#include <memory>

#include "peers/frontier_explorer.h"
#include "peers/racer_planner.h"

namespace si::peers {

sim::DepthCameraConfig PeerDepthCamera(bool plus) {
  sim::DepthCameraConfig camera;
  camera.enabled = true;
  camera.hfov_deg = 80.0;
  camera.vfov_deg = 64.0;
  camera.width_px = 64;
  camera.height_px = 48;
  camera.max_range_m = plus ? 50.0 : 4.5;  // "+": the lidar's range
  camera.rate_hz = plus ? 2.0 : 5.0;
  return camera;
}

sim::PlannerFactory MakeFrontierFactory(const FrontierPlannerConfig& config) {
  return [config](const sim::RosterEntry& node) -> Expected<std::unique_ptr<sim::Planner>> {
    if (node.role == sim::NodeRole::kGcs) return std::unique_ptr<sim::Planner>(std::make_unique<sim::IdlePlanner>());
    return std::unique_ptr<sim::Planner>(std::make_unique<FrontierPlanner>(config, node.name));
  };
}

sim::PlannerFactory MakeRacerFactory(const RacerPlannerConfig& config) {
  return [config](const sim::RosterEntry& node) -> Expected<std::unique_ptr<sim::Planner>> {
    if (node.role == sim::NodeRole::kGcs) return std::unique_ptr<sim::Planner>(std::make_unique<sim::IdlePlanner>());
    return std::unique_ptr<sim::Planner>(std::make_unique<RacerPlanner>(config, node.name));
  };
}

}  // namespace si::peers
