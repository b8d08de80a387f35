#include "coverage/coverage_strategy.h"

#include <memory>

#include "coverage/coverage_planner.h"

namespace si::coverage {

Expected<sim::PlannerFactory> MakeCoverageFactory(const std::optional<std::filesystem::path>& config_file) {
  CoverageConfig config;
  if (config_file) {
    auto loaded = LoadCoverageConfig(*config_file);
    if (!loaded) return loaded.error();
    config = *loaded;
  }
  if (const Status valid = config.Validate(); !valid) return valid.error();
  return sim::PlannerFactory([config](const sim::RosterEntry& node) -> Expected<std::unique_ptr<sim::Planner>> {
    if (node.role == sim::NodeRole::kGcs) return std::unique_ptr<sim::Planner>(std::make_unique<CoverageGcsPlanner>());
    return std::unique_ptr<sim::Planner>(std::make_unique<CoveragePlanner>(config, node.name, node.role));
  });
}

}  // namespace si::coverage
