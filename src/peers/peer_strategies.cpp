#include "peers/peer_strategies.h"

#include <memory>

#include "peers/frontier_explorer.h"
#include "peers/peer_config.h"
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
  camera.mount = sim::DepthMount::kBody;
  return camera;
}

namespace {

Expected<FrontierPlannerConfig> Configure(FrontierPlannerConfig config, GimbalAim aim,
                                          const std::optional<std::filesystem::path>& config_file) {
  config.gimbal = aim;
  if (config_file) {
    auto loaded = LoadPeerConfig(*config_file, config);
    if (!loaded) return loaded.error();
    config = *loaded;
  }
  if (const Status valid = ValidatePeerConfig(config); !valid) return valid.error();
  return config;
}

}  // namespace

Expected<sim::PlannerFactory> MakeFrontierFactory(FrontierPlannerConfig base, GimbalAim aim,
                                                  const std::optional<std::filesystem::path>& config_file) {
  auto configured = Configure(std::move(base), aim, config_file);
  if (!configured) return configured.error();
  return sim::PlannerFactory([config = *configured](const sim::RosterEntry& node) -> Expected<std::unique_ptr<sim::Planner>> {
    if (node.role == sim::NodeRole::kGcs) return std::unique_ptr<sim::Planner>(std::make_unique<sim::IdlePlanner>());
    return std::unique_ptr<sim::Planner>(std::make_unique<FrontierPlanner>(config, node.name));
  });
}

Expected<sim::PlannerFactory> MakeRacerFactory(GimbalAim aim, const std::optional<std::filesystem::path>& config_file) {
  RacerPlannerConfig config;
  auto configured = Configure(config.explorer, aim, config_file);
  if (!configured) return configured.error();
  config.explorer = *configured;
  return sim::PlannerFactory([config](const sim::RosterEntry& node) -> Expected<std::unique_ptr<sim::Planner>> {
    if (node.role == sim::NodeRole::kGcs) return std::unique_ptr<sim::Planner>(std::make_unique<sim::IdlePlanner>());
    return std::unique_ptr<sim::Planner>(std::make_unique<RacerPlanner>(config, node.name));
  });
}

}  // namespace si::peers
