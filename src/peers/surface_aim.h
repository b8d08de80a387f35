#pragma once
// `gimbal: surface` of the peers: the capture camera aimed at the nearest mapped surface within reach.

#include <optional>

#include "peers/frontier_map.h"
#include "sim/gimbal.h"

namespace si::peers {

struct GimbalReach {
  double max_pitch_deg = 80.0;  // CARIC's gimbal (docs/caric-rules.md §6)
  double max_yaw_deg = 90.0;    // relative to the heading
};

// The centre of the nearest occupied in-scope voxel within range_m of `at_m` whose direction the gimbal
// reaches from heading `yaw_rad`. Ties: the first in (z, y, x) order of offsets. None: nothing there.
std::optional<Vec3> NearestSurface(const FrontierMap& map, const Vec3& at_m, double yaw_rad, double range_m,
                                   const GimbalReach& reach);

// The angle command that points the camera from `at_m` (heading `yaw_rad`) at `target_m`, clamped to reach.
sim::GimbalCommand GimbalToward(const Vec3& at_m, double yaw_rad, const Vec3& target_m, const GimbalReach& reach);

}  // namespace si::peers
