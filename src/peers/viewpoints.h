#pragma once
// One viewpoint per frontier cluster (FUEL): candidates on rings around the cluster's centroid, kept
// when they are in known free space away from obstacles; the one seeing the most cluster voxels within
// the sensor's range and field of view wins. The depth camera is fixed to the body, level: a viewpoint
// is a position and a yaw (facing the centroid), and a voxel is in view when its bearing is within half
// the horizontal and its elevation within half the vertical field of view.

#include <optional>

#include "peers/frontier_clusters.h"
#include "peers/frontier_map.h"

namespace si::peers {

struct ViewpointConfig {
  double min_distance_m = 2.0;  // candidate ring radii, from the centroid
  double max_distance_m = 4.0;
  int rings = 2;
  int yaw_samples = 12;
  double sensor_range_m = 4.5;
  double hfov_deg = 80.0;
  double vfov_deg = 64.0;
  double min_altitude_m = 2.0;  // world z
  // Unknown voxels outside the boxes count as safe (FUEL-like: the approach from the spawns crosses
  // them). Ours for every peer (FuelConfig, FuelPlusConfig): false; the body-fixed camera carves the
  // way ahead as the drone flies toward the boxes through what it has seen.
  bool unknown_outside_scope_safe = true;
};

struct Viewpoint {
  Vec3 position_m = Vec3::Zero();
  double yaw_rad = 0.0;  // facing the centroid
  int coverage = 0;      // cluster voxels in range and field of view
};

// Known free, not next to an occupied voxel, above the minimum altitude. Outside the scope (the boxes)
// unknown counts as free: nothing is mapped there.
bool SafeVoxel(const FrontierMap& map, const VoxelIndex& v, double min_altitude_m,
               bool unknown_outside_scope_safe = true);

std::optional<Viewpoint> ChooseViewpoint(const FrontierMap& map, const FrontierCluster& cluster,
                                         const ViewpointConfig& config);

}  // namespace si::peers
