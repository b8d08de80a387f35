#pragma once
// sim::Model: everything about a mission that does not change while it runs — the scenario, the ray
// caster over its mesh, the capture scorer, each vehicle's dynamics and gimbal, the sensors, the
// roster and the mission config. Built once and checked by MakeModel, then only read (shared as
// std::shared_ptr<const Model>); what changes is in sim::State (sim/state.h).

#include <memory>
#include <vector>

#include "core/error.h"
#include "scenario/scenario.h"
#include "sim/clock.h"
#include "sim/gimbal.h"
#include "sim/lidar.h"
#include "sim/mission_config.h"
#include "sim/planner.h"
#include "sim/scoring.h"
#include "sim/vehicle.h"
#include "world/ray_caster.h"

namespace si::sim {

// The GCS body: a 0.1 x 0.1 x 0.16 m box, as the smallest vertical cylinder around it.
constexpr double kGcsRadius_m = 0.0707;
constexpr double kGcsHalfHeight_m = 0.08;
constexpr double kGcsAntennaOffset_m = 0.1;

// One vehicle of the fleet: where it starts and how it flies.
struct ModelVehicle {
  VehicleSpawn spawn;
  VehicleModel model;
  VehicleDynamics dynamics;
  Gimbal gimbal;

  [[nodiscard]] VerticalCylinder BodyAt(const Vec3& position_m) const {
    return VerticalCylinder{position_m, model.body_radius_m, model.body_half_height_m};
  }
};

struct Model {
  const Scenario* scenario = nullptr;  // outlives the model
  std::shared_ptr<const RayCaster> caster;
  std::unique_ptr<const CaptureScorer> scorer;  // uses *caster
  MissionConfig config;
  std::vector<ModelVehicle> vehicles;  // explorers first, then photographers (SelectFleet)
  std::vector<RosterEntry> roster;     // node 0 is the GCS, node i + 1 is vehicles[i]
  Lidar lidar;
  VerticalCylinder gcs_body;
  double time_limit_s = 0.0;  // the config's, or the scenario's when the config has none
  Tick limit_ticks = 0;
  Tick max_wait_ticks = 0;
  Tick depth_period_ticks = 40;
};

// Checks the config against the scenario (time limit, depth camera, fault names, spawns clear of the
// structure) and builds the model. `caster` may be a ray caster already built over the scenario's
// mesh (its BVH is then shared by every model of that scenario); null builds one.
Expected<std::shared_ptr<const Model>> MakeModel(const Scenario& scenario, const MissionConfig& config,
                                                 std::shared_ptr<const RayCaster> caster = nullptr);

}  // namespace si::sim
