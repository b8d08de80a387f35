#pragma once
// Path following and aiming for a `caric` UAV (docs/caric-rules.md §16.4-§16.6): A* plans on the
// submap or the global map, the setpoint that follows the path (yielding to vehicles that rank higher,
// stopping when the map changes under the path), and the gimbal aimed at occupied voxels in turn.

#include <cstdint>
#include <string>
#include <vector>

#include "caric/caric_config.h"
#include "caric/caric_vehicle_state.h"
#include "sim/planner.h"

namespace si::caric {

// The goal of a path is reached within this.
inline constexpr double kCaricArrive_m = 0.7;

// Camera angles (angle mode) that point the camera from `from_W` at `target_W`, given the body yaw:
// gimbal yaw relative to the body (clamped to the yaw limit), pitch positive down (clamped), and the
// world yaw the camera should have.
struct GimbalAim {
  double world_yaw_rad = 0.0;
  double gimbal_yaw_rad = 0.0;
  double pitch_rad = 0.0;
};
GimbalAim AimAt(const Vec3& from_W, const Vec3& target_W, double body_yaw_rad, const CaricConfig& config);
// True when the gimbal state points within the tolerance of `aim`.
bool AimReached(const GimbalAim& aim, double body_yaw_rad, const sim::GimbalState& gimbal, const CaricConfig& config);

// Plans from the vehicle's position to `target_W` (submap `map_id` when both ends are inside it, else
// the global map, with a voxel of clearance when it can) and makes it the path, around the voxels of
// the others heard (except those in `ignore`). Returns false when no path was found; the path is then
// empty. Blind, only the way home may use the global map.
bool PlanTo(CaricVehicle& v, const Vec3& target_W, std::uint16_t map_id, int max_expansions,
            const std::vector<std::string>& ignore);
// The path through `voxels` of `m`, after the first (where the vehicle is).
void SetPath(CaricVehicle& v, const map::VoxelMap& m, const std::vector<map::VoxelIndex>& voxels);
// Aims at the occupied face neighbours of voxel `voxel` of `m` (not the ground), from where it is.
void StartAiming(CaricVehicle& v, const map::VoxelMap& m, const map::VoxelIndex& voxel, double time_s);
// The setpoint and gimbal command of this tick: aiming, else the next waypoint of the path (yielding,
// and stopping when the path is no longer passable), else holding.
void MoveAndAim(CaricVehicle& v, const sim::Observation& obs, sim::PlannerOutput& out);

}  // namespace si::caric
