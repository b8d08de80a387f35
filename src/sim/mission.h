#pragma once
// Runs one mission: the immutable scenario, a fleet, one planner per node, stepped tick by tick until
// the time limit. The simulator owns all true state; planners get observations only.

#include <functional>
#include <memory>
#include <string>

#include "core/error.h"
#include "scenario/scenario.h"
#include "sim/depth_camera.h"
#include "sim/faults.h"
#include "sim/fleet.h"
#include "sim/planner.h"
#include "sim/result.h"

namespace si::sim {

class ReplayWriter;

enum class CommMode { kLineOfSight, kUnlimited };
const char* CommModeName(CommMode mode);

struct MissionConfig {
  std::string strategy = "waypoints";  // recorded in the result; the planners come from the factory
  FleetSize fleet;                     // {0, 0}: the scenario's own vehicles
  std::uint64_t seed = 0;
  double time_limit_s = 0.0;  // 0: the scenario's limit
  CommMode comm_mode = CommMode::kLineOfSight;
  int threads = 0;  // worker threads for sensors; 0: all cores
  // The mission clock starts when a UAV is airborne (z > 0.1 m, speed > 0.1 m/s), or after this long.
  double max_wait_for_takeoff_s = 60.0;
  DepthCameraConfig depth_camera;  // off by default; every UAV carries it when enabled
  FaultSchedule faults;            // none by default; names must be nodes of the mission
};

// Makes the planner of one node (the GCS is roster entry 0). An error aborts the mission start.
using PlannerFactory = std::function<Expected<std::unique_ptr<Planner>>(const RosterEntry& node)>;

// Called about once per simulated second with the mission time and the current GCS score.
using ProgressCallback = std::function<void(double mission_time_s, double time_limit_s, double score)>;

// Bad configurations (a spawn inside the structure, a planner that cannot be made) are Errors; what
// happens during the mission (collisions, planner exceptions) is in the result.
Expected<MissionResult> RunMission(const Scenario& scenario, const MissionConfig& config,
                                   const PlannerFactory& make_planner, const ProgressCallback& progress = {},
                                   ReplayWriter* replay = nullptr);

}  // namespace si::sim
