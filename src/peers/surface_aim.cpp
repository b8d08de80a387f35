#include "peers/surface_aim.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace si::peers {

std::optional<Vec3> NearestSurface(const FrontierMap& map, const Vec3& at_m, double yaw_rad, double range_m,
                                   const GimbalReach& reach) {
  const VoxelIndex c = map.IndexOf(at_m);
  const double vs = map.voxel_size_m();
  const int shells = static_cast<int>(std::ceil(range_m / vs));
  const double max_pitch = DegToRad(reach.max_pitch_deg);
  const double max_yaw = DegToRad(reach.max_yaw_deg);
  std::optional<Vec3> best;
  double best_d = range_m;
  // Shells of growing Chebyshev radius r: a voxel centre of shell r is at least (r - 0.5) voxels away
  // from any point of the centre voxel, so the search ends once that passes the best distance.
  for (int r = 0; r <= shells && (r - 0.5) * vs <= best_d; ++r) {
    for (int dz = -r; dz <= r; ++dz) {
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != r) continue;
          const VoxelIndex v{c.x + dx, c.y + dy, c.z + dz};
          if (!map.InScope(v) || map.At(v) != VoxelState::kOccupied) continue;
          const Vec3 p = map.Center(v);
          const Vec3 d = p - at_m;
          const double n = d.norm();
          if (n < 1e-6 || n > best_d || (best && n == best_d)) continue;
          const double bearing = std::remainder(std::atan2(d.y(), d.x()) - yaw_rad, 2 * kPi);
          const double pitch_down = std::atan2(-d.z(), d.head<2>().norm());
          if (std::abs(bearing) > max_yaw || std::abs(pitch_down) > max_pitch) continue;
          best = p;
          best_d = n;
        }
      }
    }
  }
  return best;
}

sim::GimbalCommand GimbalToward(const Vec3& at_m, double yaw_rad, const Vec3& target_m, const GimbalReach& reach) {
  const Vec3 d = target_m - at_m;
  const double max_pitch = DegToRad(reach.max_pitch_deg);
  const double max_yaw = DegToRad(reach.max_yaw_deg);
  sim::GimbalCommand g;
  g.yaw = std::clamp(std::remainder(std::atan2(d.y(), d.x()) - yaw_rad, 2 * kPi), -max_yaw, max_yaw);
  g.pitch = std::clamp(std::atan2(-d.z(), d.head<2>().norm()), -max_pitch, max_pitch);
  return g;
}

}  // namespace si::peers
