#include "cyclops/cyclops_strategy.h"

#include <memory>

#include "cyclops/cyclops_config.h"
#include "cyclops/cyclops_planner.h"

namespace si::cyclops {

Expected<sim::PlannerFactory> MakeCyclopsFactory(const std::optional<std::filesystem::path>& config_file) {
  CyclopsConfig config;
  if (config_file) {
    auto loaded = LoadCyclopsConfig(*config_file);
    if (!loaded) return loaded.error();
    config = *loaded;
  }
  if (const Status valid = config.Validate(); !valid) return valid.error();
  return sim::PlannerFactory([config](const sim::RosterEntry& node) -> Expected<std::unique_ptr<sim::Planner>> {
    if (node.role == sim::NodeRole::kGcs) return std::unique_ptr<sim::Planner>(std::make_unique<CyclopsGcsPlanner>(config));
    return std::unique_ptr<sim::Planner>(std::make_unique<CyclopsVehiclePlanner>(config, node.name, node.role));
  });
}

}  // namespace si::cyclops
