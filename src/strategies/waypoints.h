#pragma once
// `waypoints`: each UAV flies a scripted list of waypoints, from a YAML file or, without one, a plan
// made from the inspection boxes alone (which every planner knows): loops around the boxes' common
// footprint at a stand-off, one height band per vehicle, camera turned toward the structure. It knows
// nothing of the mesh, so a plan through the structure is the script's fault, not the simulator's.
//
// Waypoint file (YAML):
//   cruise_speed_mps: 2.0          # optional, default 2.0
//   vehicles:
//     jurong:
//       - {position_m: [0, 5, 10], yaw_deg: 0, gimbal_pitch_deg: 10, gimbal_yaw_deg: 0, hold_s: 2}
//     changi: [...]
// A vehicle not listed hovers 3 m above its spawn. After its last waypoint a vehicle holds there.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "sim/planner.h"

namespace si::strategies {

struct Waypoint {
  Vec3 position_m = Vec3::Zero();
  double yaw_rad = 0.0;
  double gimbal_pitch_rad = 0.0;
  double gimbal_yaw_rad = 0.0;
  double hold_s = 0.0;
};

struct WaypointPlan {
  double cruise_speed_mps = 2.0;
  std::map<std::string, std::vector<Waypoint>> vehicles;
};

struct WaypointsConfig {
  double cruise_speed_mps = 2.0;
  double arrive_radius_m = 0.5;         // a waypoint is reached within this distance
  double velocity_mode_beyond_m = 2.0;  // farther than this: velocity command toward it, else position
  // Box-derived plan (no file): stand-off outside the boxes' footprint and the height step.
  double standoff_m = 6.0;
  double layer_step_m = 6.0;
  double min_height_m = 3.0;
};

Expected<WaypointPlan> LoadWaypointPlan(const std::filesystem::path& path);
// The same from YAML text (`file_name` names it in errors).
Expected<WaypointPlan> ParseWaypointPlan(const std::string& yaml_text, const std::string& file_name);

// The `waypoints` strategy: every vehicle flies its list from `plan_file` (none, or a vehicle the
// file does not name: it holds at its spawn); the GCS idles.
Expected<sim::PlannerFactory> MakeWaypointsFactory(const std::optional<std::filesystem::path>& plan_file);

class WaypointsPlanner final : public sim::Planner {
 public:
  // `script` null: build the plan from the boxes at the first tick.
  WaypointsPlanner(const WaypointsConfig& config, const std::vector<Waypoint>* script);
  sim::PlannerOutput Tick(const sim::Observation& observation) override;

  // The box-derived plan for vehicle `index` of `count` (exposed for tests).
  static std::vector<Waypoint> PlanFromBoxes(const std::vector<OrientedBox>& boxes, std::size_t index,
                                             std::size_t count, const Vec3& spawn_m, const WaypointsConfig& config);

 private:
  WaypointsConfig config_;
  bool scripted_ = false;
  bool planned_ = false;
  std::vector<Waypoint> plan_;
  std::size_t next_ = 0;
  double hold_until_s_ = -1.0;
};

}  // namespace si::strategies
