#pragma once
// What a mission is asked to be, beyond its scenario: the fleet, the limits, the comm rule, sensors
// and faults. Checked once by MakeModel (sim/model.h).

#include <cstdint>
#include <string>

#include "sim/depth_camera.h"
#include "sim/faults.h"
#include "sim/fleet.h"

namespace si::sim {

enum class CommMode { kLineOfSight, kUnlimited };
const char* CommModeName(CommMode mode);

struct MissionConfig {
  std::string strategy = "waypoints";  // recorded in the result; the planners come from the factory
  FleetSize fleet;                     // {0, 0}: the scenario's own vehicles
  std::uint64_t seed = 0;
  double time_limit_s = 0.0;  // 0: the scenario's limit
  CommMode comm_mode = CommMode::kLineOfSight;
  int threads = 0;  // worker threads (sensors, planners, the first part of each tick); 0: all cores
  // The mission clock starts when a UAV is airborne (z > 0.1 m, speed > 0.1 m/s), or after this long.
  double max_wait_for_takeoff_s = 60.0;
  DepthCameraConfig depth_camera;  // off by default; every UAV carries it when enabled
  FaultSchedule faults;            // none by default; names must be nodes of the mission
};

}  // namespace si::sim
