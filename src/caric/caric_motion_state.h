#pragma once
// What a `caric` UAV is flying and aiming at (caric/caric_motion.h moves it along).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/math.h"
#include "map/voxel_index.h"

namespace si::caric {

struct CaricMotionState {
  // The path: world points still to fly, the last one the goal, and their voxels in map `path_map`.
  std::vector<Vec3> path;
  std::vector<map::VoxelIndex> path_voxels;  // after arrival it keeps the last voxel (where it is)
  std::uint16_t path_map = 0;
  bool mark_path_visited = false;  // mark each voxel passed visited (a layer flown without aiming)
  double last_plan_s = -1e9;
  bool blocked = false;

  // Where it holds when there is no path, and the yaw it holds.
  Vec3 hold_m = Vec3::Zero();
  double hold_yaw_rad = 0.0;

  // Aiming: the occupied voxel centres to point the camera at in turn, from aim_position_m.
  std::vector<Vec3> aim_targets;
  std::size_t aim_index = 0;
  double aim_start_s = 0.0;
  Vec3 aim_position_m = Vec3::Zero();

  // No path to fly and nothing to aim at.
  [[nodiscard]] bool Idle() const { return path.empty() && aim_targets.empty(); }
  void ClearPath() {
    path.clear();
    path_voxels.clear();
  }
};

}  // namespace si::caric
