#include "planners/registry.h"

#include <algorithm>
#include <memory>

#include "planners/hover.h"
#include "planners/waypoints.h"

namespace si::planners {

const std::vector<std::string>& StrategyNames() {
  static const std::vector<std::string> names = {"waypoints", "hover"};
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
  std::string names;
  for (const auto& n : StrategyNames()) names += (names.empty() ? "" : ", ") + n;
  return Error{"unknown strategy '" + strategy + "' (available: " + names + ")"};
}

}  // namespace si::planners
