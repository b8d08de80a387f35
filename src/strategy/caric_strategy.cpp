#include "strategy/caric_strategy.h"

#include <memory>

#include "strategy/caric_vehicle_planner.h"
#include "strategy/gcs_planner.h"

namespace si::strategy {

Expected<sim::PlannerFactory> MakeCaricFactory(const CaricConfig& defaults,
                                               const std::optional<std::filesystem::path>& config_file) {
  CaricConfig config = defaults;
  if (config_file) {
    auto loaded = LoadCaricConfig(*config_file);
    if (!loaded) return loaded.error();
    config = *loaded;
  }
  if (const Status valid = config.Validate(); !valid) return valid.error();
  return sim::PlannerFactory([config](const sim::RosterEntry& node) -> Expected<std::unique_ptr<sim::Planner>> {
    if (node.role == sim::NodeRole::kGcs) return std::unique_ptr<sim::Planner>(std::make_unique<GcsPlanner>(config));
    return std::unique_ptr<sim::Planner>(std::make_unique<CaricVehiclePlanner>(config, node.name, node.role));
  });
}

}  // namespace si::strategy
