#include "strategy/caric_strategy.h"

#include "sim/role_factory.h"
#include "strategy/caric_vehicle_planner.h"
#include "strategy/gcs_planner.h"

namespace si::strategy {

Expected<sim::PlannerFactory> MakeCaricFactory(const CaricConfig& defaults,
                                               const std::optional<std::filesystem::path>& config_file) {
  return sim::MakeRoleFactory<CaricConfig, GcsPlanner, CaricVehiclePlanner>(
      sim::ResolveConfig(defaults, config_file, LoadCaricConfig, &CaricConfig::Validate));
}

}  // namespace si::strategy
