#pragma once
// What the searches need to know of a map: its index bounds and which voxels are blocked. The searches
// never see a map class, so that they work on the global map, on a submap (in the submap's own index
// space) or on a test grid alike; binding one is a line:
//   GridView view{submap_bounds, [&](const VoxelIndex& v) { return submap.IsOccupied(v); }};

#include <algorithm>
#include <functional>
#include <span>
#include <vector>

#include "map/voxel_index.h"

namespace si::search {

using map::VoxelIndex;

// An inclusive box of voxel indices. Empty when any max < min.
struct IndexBox {
  VoxelIndex min;
  VoxelIndex max;

  [[nodiscard]] bool Contains(const VoxelIndex& v) const {
    return v.x >= min.x && v.x <= max.x && v.y >= min.y && v.y <= max.y && v.z >= min.z && v.z <= max.z;
  }
  [[nodiscard]] bool Empty() const { return max.x < min.x || max.y < min.y || max.z < min.z; }
};

// A non-owning view of a map. `blocked` is only called for voxels inside `bounds`; outside them
// everything counts as blocked (the searches never leave the map).
// `step_blocked` (optional): a step between two voxels that are not blocked may still not be taken
// (a direction-dependent rule); unlike `blocked`, its answer is not cached per voxel, so the voxel may
// be entered by another step.
struct GridView {
  IndexBox bounds;
  std::function<bool(const VoxelIndex&)> blocked;
  std::function<bool(const VoxelIndex& from, const VoxelIndex& to)> step_blocked = nullptr;
};

// A small set of voxels with ordered lookups: the per-query temporary obstacles (other vehicles'
// current and next voxels, a handful). A sorted vector beats a hash set at this size and is
// deterministic.
class VoxelSet {
 public:
  VoxelSet() = default;
  explicit VoxelSet(std::span<const VoxelIndex> voxels) : voxels_(voxels.begin(), voxels.end()) {
    std::sort(voxels_.begin(), voxels_.end());
    voxels_.erase(std::unique(voxels_.begin(), voxels_.end()), voxels_.end());
  }
  [[nodiscard]] bool Contains(const VoxelIndex& v) const {
    return std::binary_search(voxels_.begin(), voxels_.end(), v);
  }

 private:
  std::vector<VoxelIndex> voxels_;
};

}  // namespace si::search
