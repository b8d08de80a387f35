#include "planners/registry.h"

#include <algorithm>
#include <memory>

#include "planners/hover.h"
#include "planners/waypoints.h"
#include "strategy/caric_config.h"
#include "strategy/caric_vehicle_planner.h"
#include "strategy/gcs_planner.h"

namespace si::planners {

const std::vector<std::string>& StrategyNames() {
  static const std::vector<std::string> names = {"waypoints", "hover", "caric", "caric-reference"};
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
  std::string names;
  for (const auto& n : StrategyNames()) names += (names.empty() ? "" : ", ") + n;
  return Error{"unknown strategy '" + strategy + "' (available: " + names + ")"};
}

}  // namespace si::planners
