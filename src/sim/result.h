#pragma once
// What a mission produces. Everything but the wall-time fields is deterministic for the same inputs.

#include <string>
#include <utility>
#include <vector>

#include "core/math.h"

namespace si::sim {

// Near misses are measured within this range (centre of a body to the nearest structure or to another
// body's centre, 10 Hz once the clock runs); a mission that never came nearer reports this value.
constexpr double kNearMissRange_m = 10.0;

struct CollisionEvent {
  double time_s = 0.0;
  std::string vehicle;
  std::string other;  // "structure", "gcs" or another vehicle's name
  Vec3 position_m = Vec3::Zero();
};

constexpr double kStillSpeed_mps = 0.2;  // "holding still" at the end of a mission
// A vehicle that never got this far (horizontally) from its spawn never went anywhere: it stayed on
// the ground, or climbed and came down or hovered above it. A failure of its planner (bench's safety
// table counts it beside collisions), unless a fault killed it first. The radius "home" is measured by.
constexpr double kHomeRadius_m = 2.0;

// A planner that threw: it is stopped for good and its vehicle holds (the GCS's node is "gcs").
struct PlannerError {
  double time_s = 0.0;  // mission time
  std::string node;
  std::string what;
};

struct VehicleResult {
  std::string name;
  std::string role;
  bool alive = true;
  double distance_m = 0.0;
  std::size_t comm_bytes_sent = 0;
  std::size_t messages_sent = 0;
  std::size_t rejected_setpoints = 0;  // NaN/Inf setpoints ignored (the vehicle held)
  std::string planner_error;           // what the planner threw, if it did (it was then stopped)
  Vec3 final_position_m = Vec3::Zero();
  bool ended_home = false;  // alive and, at the end, within kHomeRadius_m (horizontally) of where it started
  double final_speed_mps = 0.0;
  bool ended_still = false;        // alive and slower than kStillSpeed_mps at the end
  // Closest its centre came to the structure (ground excluded) while airborne; kNearMissRange_m if never
  // nearer.
  double min_structure_distance_m = kNearMissRange_m;
  double best_record_sum = 0.0;    // Σ of this vehicle's own best captures (uploaded or not)
  std::vector<int> boxes_entered;  // indices of the inspection boxes its true position was inside (10 Hz)
  bool killed_by_fault = false;
  double max_climb_m = 0.0;      // the highest its body rose above its spawn while alive
  double max_departure_m = 0.0;  // the farthest (horizontally) its body got from its spawn while alive
  // It never left its spawn's column the whole mission (and no fault killed it first).
  [[nodiscard]] bool never_left_spawn() const { return max_departure_m < kHomeRadius_m && !killed_by_fault; }
};

// A fault of the schedule as it took effect.
struct FaultEvent {
  double time_s = 0.0;  // mission time
  std::string what;     // e.g. "kill photographer-1", "links of explorer-1 cut", "lidar of explorer-1 back"
};

// Wall-clock seconds per part of the step loop.
struct TimeProfile {
  double lidar_s = 0.0;
  double depth_s = 0.0;
  double capture_s = 0.0;
  double topology_s = 0.0;
  double collision_s = 0.0;
  double planner_s = 0.0;
  double rest_s = 0.0;
  std::size_t lidar_rays = 0;
  std::size_t depth_rays = 0;
  std::size_t capture_rays = 0;
  std::size_t topology_rays = 0;
  // CPU time (of the simulator's thread) of single planner ticks, every node and the GCS included, in
  // milliseconds.
  std::size_t planner_ticks = 0;
  double planner_tick_median_ms = 0.0;
  double planner_tick_p99_ms = 0.0;
  double planner_tick_max_ms = 0.0;
};

struct MissionResult {
  std::string scenario;
  std::string strategy;
  std::string fleet;
  std::uint64_t seed = 0;
  std::string comm_mode;
  double time_limit_s = 0.0;
  double mission_start_s = 0.0;  // simulated time at which the mission clock started
  double score = 0.0;            // Σ of the GCS record, frozen at the time limit
  double max_score = 0.0;        // number of interest points
  std::size_t points_detected = 0;
  std::vector<CollisionEvent> collisions;
  std::vector<FaultEvent> faults;
  std::vector<PlannerError> planner_errors;  // in the order they happened
  // Closest two airborne vehicles' centres came (a take-off beside a neighbour on the ground is not
  // counted); kNearMissRange_m if never nearer.
  double min_separation_m = kNearMissRange_m;
  std::size_t vehicles_alive = 0;
  std::size_t comm_bytes = 0;
  std::vector<std::pair<double, double>> timeline;  // (mission time s, score), 1 Hz
  std::vector<VehicleResult> vehicles;
  std::vector<std::string> warnings;
  // Not deterministic:
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;
  TimeProfile profile;
};

}  // namespace si::sim
