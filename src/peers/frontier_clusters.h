#pragma once
// Frontier clusters (FUEL): 26-connected groups of frontier voxels, split along their longest axis
// until no cluster spans more than max_extent_voxels, and small ones dropped.

#include <vector>

#include "core/math.h"
#include "map/voxel_index.h"

namespace si::peers {

struct ClusterConfig {
  int max_extent_voxels = 6;   // a cluster's bounding box is at most this many voxels along each axis
  int min_cluster_voxels = 3;  // smaller clusters are ignored (sensor noise, one-voxel gaps)
};

struct FrontierCluster {
  std::vector<map::VoxelIndex> voxels;  // sorted (VoxelIndex order)
  Vec3 centroid_vox = Vec3::Zero();     // mean voxel centre, in voxel units (index + 0.5)
  map::VoxelIndex min;
  map::VoxelIndex max;
};

// Clusters of `frontier` (any order); the result is ordered by each cluster's smallest voxel.
std::vector<FrontierCluster> ClusterFrontier(std::vector<map::VoxelIndex> frontier, const ClusterConfig& config);

}  // namespace si::peers
