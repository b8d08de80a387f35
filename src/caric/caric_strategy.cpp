#include "caric/caric_strategy.h"

#include "caric/caric_vehicle_planner.h"
#include "caric/gcs_planner.h"
#include "sim/role_factory.h"

namespace si::caric {

Expected<sim::PlannerFactory> MakeCaricFactory(const CaricConfig& defaults,
                                               const std::optional<std::filesystem::path>& config_file) {
  return sim::MakeRoleFactory<CaricConfig, GcsPlanner, CaricVehiclePlanner>(
      sim::ResolveConfig(defaults, config_file, LoadCaricConfig, &CaricConfig::Validate));
}

}  // namespace si::caric
