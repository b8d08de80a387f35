#include "coverage/coverage_strategy.h"

#include "coverage/coverage_planner.h"
#include "sim/role_factory.h"

namespace si::coverage {

Expected<sim::PlannerFactory> MakeCoverageFactory(const std::optional<std::filesystem::path>& config_file) {
  return sim::MakeRoleFactory<CoverageConfig, CoverageGcsPlanner, CoveragePlanner>(
      sim::ResolveConfig(CoverageConfig{}, config_file, LoadCoverageConfig, &CoverageConfig::Validate));
}

}  // namespace si::coverage
