#include "peers/viewpoints.h"

#include <cmath>

namespace si::peers {

bool SafeVoxel(const FrontierMap& map, const VoxelIndex& v, double min_altitude_m, bool unknown_outside_scope_safe) {
  if (!map.InBounds(v) || map.NearOccupied(v)) return false;
  if (map.Center(v).z() < min_altitude_m) return false;
  const VoxelState s = map.At(v);
  if (s == VoxelState::kFree) return true;
  return unknown_outside_scope_safe && s == VoxelState::kUnknown && !map.InScope(v);
}

std::optional<Viewpoint> ChooseViewpoint(const FrontierMap& map, const FrontierCluster& cluster,
                                         const ViewpointConfig& config) {
  const Vec3 centroid_m = map.origin_m() + map.voxel_size_m() * cluster.centroid_vox;
  const double half_h = DegToRad(config.hfov_deg) / 2;
  const double half_v = DegToRad(config.vfov_deg) / 2;
  const double range2 = config.sensor_range_m * config.sensor_range_m;
  std::optional<Viewpoint> best;
  for (int r = 0; r < config.rings; ++r) {
    const double radius = config.rings == 1 ? config.min_distance_m
                                            : config.min_distance_m + (config.max_distance_m - config.min_distance_m) *
                                                                          r / (config.rings - 1);
    for (const double elevation_deg : {0.0, 30.0, -30.0}) {
      for (int k = 0; k < config.yaw_samples; ++k) {
        const double a = 2.0 * kPi * k / config.yaw_samples;
        const double el = DegToRad(elevation_deg);
        const Vec3 p = centroid_m + radius * Vec3(std::cos(el) * std::cos(a), std::cos(el) * std::sin(a), std::sin(el));
        if (!SafeVoxel(map, map.IndexOf(p), config.min_altitude_m, config.unknown_outside_scope_safe)) continue;
        const Vec3 look = centroid_m - p;
        const double yaw = std::atan2(look.y(), look.x());
        int coverage = 0;
        for (const auto& v : cluster.voxels) {
          const Vec3 d = map.Center(v) - p;
          if (d.squaredNorm() > range2) continue;
          const double dyaw = std::remainder(std::atan2(d.y(), d.x()) - yaw, 2 * kPi);
          const double elevation = std::atan2(d.z(), d.head<2>().norm());
          if (std::abs(dyaw) <= half_h && std::abs(elevation) <= half_v) ++coverage;
        }
        if (!best || coverage > best->coverage) best = Viewpoint{p, yaw, coverage};
      }
    }
  }
  if (best && best->coverage == 0) return std::nullopt;
  return best;
}

}  // namespace si::peers
