#include "planners/registry.h"

#include <algorithm>
#include <memory>

#include "peers/frontier_explorer.h"
#include "peers/racer_planner.h"
#include "planners/hover.h"
#include "planners/waypoints.h"
#include "strategy/caric_config.h"
#include "strategy/caric_vehicle_planner.h"
#include "strategy/gcs_planner.h"

namespace si::planners {

const std::vector<std::string>& StrategyNames() {
  static const std::vector<std::string> names = {"waypoints", "hover",         "caric",     "caric-reference",
                                                 "frontier",  "frontier-plus", "racer-plus"};
  return names;
}

Expected<sim::PlannerFactory> MakePlannerFactory(const std::string& strategy,
                                                 const std::optional<std::filesystem::path>& config_file) {
  if (strategy == "hover") {
    if (config_file) return Error{"strategy 'hover' takes no --strategy-config"};
    return sim::PlannerFactory([](const sim::RosterEntry& node) -> Expected<std::unique_ptr<sim::Planner>> {
      if (node.role == sim::NodeRole::kGcs) return std::unique_ptr<sim::Planner>(std::make_unique<IdlePlanner>());
      return std::unique_ptr<sim::Planner>(std::make_unique<HoverPlanner>());
    });
  }
  if (strategy == "waypoints") {
    std::shared_ptr<const WaypointPlan> plan;
    if (config_file) {
      auto loaded = LoadWaypointPlan(*config_file);
      if (!loaded) return loaded.error();
      plan = std::make_shared<const WaypointPlan>(std::move(*loaded));
    }
    return sim::PlannerFactory([plan](const sim::RosterEntry& node) -> Expected<std::unique_ptr<sim::Planner>> {
      if (node.role == sim::NodeRole::kGcs) return std::unique_ptr<sim::Planner>(std::make_unique<IdlePlanner>());
      WaypointsConfig config;
      if (!plan) return std::unique_ptr<sim::Planner>(std::make_unique<WaypointsPlanner>(config, nullptr));
      config.cruise_speed_mps = plan->cruise_speed_mps;
      const auto it = plan->vehicles.find(node.name);
      static const std::vector<Waypoint> kNone;
      return std::unique_ptr<sim::Planner>(
          std::make_unique<WaypointsPlanner>(config, it == plan->vehicles.end() ? &kNone : &it->second));
    });
  }
  if (strategy == "caric" || strategy == "caric-reference") {
    strategy::CaricConfig config = strategy == "caric" ? strategy::CaricConfig{} : strategy::CaricConfig::Reference();
    if (config_file) {
      auto loaded = strategy::LoadCaricConfig(*config_file);
      if (!loaded) return loaded.error();
      config = *loaded;
    }
    if (const Status valid = config.Validate(); !valid) return valid.error();
    return sim::PlannerFactory([config](const sim::RosterEntry& node) -> Expected<std::unique_ptr<sim::Planner>> {
      if (node.role == sim::NodeRole::kGcs) {
        return std::unique_ptr<sim::Planner>(std::make_unique<strategy::GcsPlanner>(config));
      }
      return std::unique_ptr<sim::Planner>(std::make_unique<strategy::CaricVehiclePlanner>(config, node.name, node.role));
    });
  }
  if (strategy == "frontier" || strategy == "frontier-plus" || strategy == "racer-plus") {
    return Error{"strategy '" + strategy + "' needs a depth camera: use MakeStrategy"};
  }
  std::string names;
  for (const auto& n : StrategyNames()) names += (names.empty() ? "" : ", ") + n;
  return Error{"unknown strategy '" + strategy + "' (available: " + names + ")"};
}

Expected<StrategySetup> MakeStrategy(const std::string& strategy,
                                     const std::optional<std::filesystem::path>& config_file) {
  const bool fuel = strategy == "frontier";
  const bool fuel_plus = strategy == "frontier-plus";
  const bool racer = strategy == "racer-plus";
  if (!fuel && !fuel_plus && !racer) {
    auto factory = MakePlannerFactory(strategy, config_file);
    if (!factory) return factory.error();
    return StrategySetup{std::move(*factory), std::nullopt, std::nullopt};
  }
  if (config_file) return Error{"strategy '" + strategy + "' takes no --strategy-config"};
  StrategySetup setup;
  sim::DepthCameraConfig camera;  // FUEL's depth camera: 80 x 64 deg
  camera.enabled = true;
  camera.hfov_deg = 80.0;
  camera.vfov_deg = 64.0;
  camera.width_px = 64;
  camera.height_px = 48;
  camera.max_range_m = fuel ? 4.5 : 50.0;  // "+": the lidar's range
  camera.rate_hz = fuel ? 5.0 : 2.0;
  setup.depth_camera = camera;
  setup.comm = fuel ? sim::CommMode::kLineOfSight : sim::CommMode::kUnlimited;
  if (racer) {
    const peers::RacerPlannerConfig config;
    setup.factory = [config](const sim::RosterEntry& node) -> Expected<std::unique_ptr<sim::Planner>> {
      if (node.role == sim::NodeRole::kGcs) return std::unique_ptr<sim::Planner>(std::make_unique<IdlePlanner>());
      return std::unique_ptr<sim::Planner>(std::make_unique<peers::RacerPlanner>(config, node.name));
    };
  } else {
    const peers::FrontierPlannerConfig config = fuel ? peers::FuelConfig() : peers::FuelPlusConfig();
    setup.factory = [config](const sim::RosterEntry& node) -> Expected<std::unique_ptr<sim::Planner>> {
      if (node.role == sim::NodeRole::kGcs) return std::unique_ptr<sim::Planner>(std::make_unique<IdlePlanner>());
      return std::unique_ptr<sim::Planner>(std::make_unique<peers::FrontierPlanner>(config, node.name));
    };
  }
  return setup;
}

}  // namespace si::planners
