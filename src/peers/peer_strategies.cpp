#include "peers/peer_strategies.h"

#include <utility>

#include "peers/frontier_explorer.h"
#include "peers/peer_config.h"
#include "peers/racer_planner.h"
#include "sim/role_factory.h"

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

// `base` with the gimbal aim `aim`, then the keys of `config_file` over it; validated.
Expected<FrontierPlannerConfig> Configure(FrontierPlannerConfig base, GimbalAim aim,
                                          const std::optional<std::filesystem::path>& config_file) {
  base.gimbal = aim;
  const auto load = [&base](const std::filesystem::path& file) { return LoadPeerConfig(file, base); };
  return sim::ResolveConfig(base, config_file, load, ValidatePeerConfig);
}

}  // namespace

Expected<sim::PlannerFactory> MakeFrontierFactory(FrontierPlannerConfig base, GimbalAim aim,
                                                  const std::optional<std::filesystem::path>& config_file) {
  return sim::MakeRoleFactory<FrontierPlannerConfig, sim::IdlePlanner, FrontierPlanner>(
      Configure(std::move(base), aim, config_file));
}

Expected<sim::PlannerFactory> MakeRacerFactory(GimbalAim aim, const std::optional<std::filesystem::path>& config_file) {
  RacerPlannerConfig config;
  auto configured = Configure(config.explorer, aim, config_file);
  if (!configured) return configured.error();
  config.explorer = *configured;
  return sim::MakeRoleFactory<RacerPlannerConfig, sim::IdlePlanner, RacerPlanner>(config);
}

}  // namespace si::peers
