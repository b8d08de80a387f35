#include "cyclops/cyclops_strategy.h"

#include "cyclops/cyclops_config.h"
#include "cyclops/cyclops_planner.h"
#include "sim/role_factory.h"

namespace si::cyclops {

Expected<sim::PlannerFactory> MakeCyclopsFactory(const std::optional<std::filesystem::path>& config_file) {
  return sim::MakeRoleFactory<CyclopsConfig, CyclopsGcsPlanner, CyclopsVehiclePlanner>(
      sim::ResolveConfig(CyclopsConfig{}, config_file, LoadCyclopsConfig, &CyclopsConfig::Validate));
}

}  // namespace si::cyclops
