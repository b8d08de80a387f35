#include "sim/model.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace si::sim {

const char* CommModeName(CommMode mode) { return mode == CommMode::kUnlimited ? "unlimited" : "line-of-sight"; }

Expected<std::shared_ptr<const Model>> MakeModel(const Scenario& scenario, const MissionConfig& config,
                                                 std::shared_ptr<const RayCaster> caster) {
  // Bounded so that every time fits the integer tick clock with room to spare (10^7 s: 116 days).
  constexpr double kMaxSeconds = 1e7;
  if (!(config.time_limit_s >= 0.0 && config.time_limit_s <= kMaxSeconds)) {
    return Error{"time limit must be a number of seconds in [0, 1e7]"};
  }
  if (!(config.max_wait_for_takeoff_s >= 0.0 && config.max_wait_for_takeoff_s <= kMaxSeconds)) {
    return Error{"the wait for take-off must be a number of seconds in [0, 1e7]"};
  }
  if (config.depth_camera.enabled && !ValidDepthCamera(config.depth_camera)) {
    return Error{"depth camera: sizes must be 1..4096 px, FOVs in (0, 180) deg, range and rate > 0"};
  }
  const FleetSize fleet = config.fleet.explorers + config.fleet.photographers > 0 ? config.fleet : FleetOf(scenario);
  const std::vector<VehicleSpawn> spawns = SelectFleet(scenario, fleet);
  if (!config.faults.empty()) {
    std::vector<std::string> nodes{"gcs"};
    for (const auto& v : spawns) nodes.push_back(v.name);
    if (auto s = ValidateFaults(config.faults, nodes); !s) return Error{"faults: " + s.error().message};
  }
  if (caster != nullptr && (caster->mesh().triangles != scenario.mesh().triangles ||
                            caster->mesh().vertices_m != scenario.mesh().vertices_m)) {
    return Error{"the ray caster given for scenario '" + scenario.name() + "' was built over another mesh"};
  }

  auto model = std::make_shared<Model>();
  model->scenario = &scenario;
  model->caster = caster != nullptr ? std::move(caster) : std::make_shared<const RayCaster>(scenario.mesh());
  model->scorer = std::make_unique<const CaptureScorer>(scenario, *model->caster);
  model->config = config;
  model->roster.push_back({"gcs", NodeRole::kGcs});
  for (const auto& spawn : spawns) {
    const VehicleModel& vm = scenario.model(spawn.role);
    model->vehicles.push_back(ModelVehicle{spawn, vm, VehicleDynamics(vm), Gimbal(scenario.spec().gimbal)});
    model->roster.push_back(
        {spawn.name, spawn.role == Role::kExplorer ? NodeRole::kExplorer : NodeRole::kPhotographer});
  }
  model->gcs_body = VerticalCylinder{scenario.gcs_position_m(), kGcsRadius_m, kGcsHalfHeight_m};
  model->time_limit_s = config.time_limit_s > 0 ? config.time_limit_s : scenario.time_limit_s();
  model->limit_ticks = SecondsToTicks(model->time_limit_s);
  model->max_wait_ticks = SecondsToTicks(config.max_wait_for_takeoff_s);
  model->depth_period_ticks = std::max<Tick>(1, SecondsToTicks(1.0 / config.depth_camera.rate_hz));

  for (const auto& v : model->vehicles) {
    if (model->caster->Overlaps(v.BodyAt(v.spawn.position_m))) {
      return Error{"vehicle '" + v.spawn.name + "' spawns inside the structure at (" +
                   std::to_string(v.spawn.position_m.x()) + ", " + std::to_string(v.spawn.position_m.y()) + ", " +
                   std::to_string(v.spawn.position_m.z()) + ")"};
    }
  }
  return std::shared_ptr<const Model>(std::move(model));
}

}  // namespace si::sim
