#pragma once
// The layer-restricted searches of exploration-inspection mode (docs/caric-rules.md §16.5), on a
// submap in its own index space, where a layer is a local z slice:
//  - NearestInLayer: the nearest voxel of a layer satisfying a predicate (interesting and unvisited),
//    reached through free voxels of that layer only;
//  - NearestOnLayerBoundary: the same for unvisited voxels on the layer's outer ring, for a layer that
//    has no occupied voxel yet (nothing to be interesting);
//  - NearestFreeInColumn: the waiting voxel, the free voxel nearest to a vehicle with the entry
//    voxel's x and y index.
// Other vehicles' current and next voxels are passed per query as temporary obstacles; as in A*, they
// do not apply to the start.
//
// Ties. Voxels are settled by a binary heap in order of distance, then of VoxelIndex (y, then x within
// a layer); the first settled target is returned, so among equally near targets the smallest index
// wins, and each voxel's path comes from its earliest settled neighbour. Distances are summed as
// integers, so equal-length alternatives tie exactly.

#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "search/grid.h"

namespace si::search {

enum class LayerMetric {
  // Paper ("modified Dijkstra"): the 8 in-layer neighbours, Euclidean step lengths 1 and sqrt(2).
  kEuclidean8,
  // Reference: unit-cost 6-connected BFS kept to the layer, i.e. its 4 in-layer face neighbours. Run
  // through the same heap, which gives BFS distances with the tie-break above.
  kUnitFace4,
};

struct LayerSearchConfig {
  LayerMetric metric = LayerMetric::kEuclidean8;
  // With kEuclidean8: may a diagonal step pass between two blocked cells (paper, reference: yes)? When
  // false, both cells it passes by must be free.
  bool allow_corner_cutting = true;

  // The reference implementation: unit-cost BFS.
  static LayerSearchConfig Reference();
};

enum class LayerSearchStatus {
  kFound,
  kNoTarget,           // no voxel satisfying the predicate is reachable within the layer
  kStartBlocked,       // the start is blocked in the grid
  kStartOutsideLayer,  // the start is outside the bounds or not in the layer: get there first
};
const char* LayerSearchStatusName(LayerSearchStatus status);

struct LayerSearchResult {
  LayerSearchStatus status = LayerSearchStatus::kNoTarget;
  VoxelIndex target;             // valid when found
  std::vector<VoxelIndex> path;  // start..target (both included) when found, else empty
  double length = 0.0;           // in voxel lengths (kUnitFace4: the number of steps)
  int settled = 0;               // voxels settled: the work done
};

using VoxelPredicate = std::function<bool(const VoxelIndex&)>;

// The nearest free voxel v of layer `layer_z` with is_target(v), the start included (distance 0: the
// caller marks its own voxel visited first if it must not count). `grid.blocked` must be set.
LayerSearchResult NearestInLayer(const GridView& grid, const VoxelIndex& start, int layer_z,
                                 const VoxelPredicate& is_target, std::span<const VoxelIndex> temporary_obstacles,
                                 const LayerSearchConfig& config);

// True for the voxels on the outer ring of their layer: x or y on the bounds' min or max.
bool OnLayerBoundary(const IndexBox& bounds, const VoxelIndex& v);

// NearestInLayer with the target "on the layer boundary and is_unvisited".
LayerSearchResult NearestOnLayerBoundary(const GridView& grid, const VoxelIndex& start, int layer_z,
                                         const VoxelPredicate& is_unvisited,
                                         std::span<const VoxelIndex> temporary_obstacles,
                                         const LayerSearchConfig& config);

// The free voxel (column_x, column_y, z) within the bounds, not a temporary obstacle, with z nearest
// to from_z; of two equally near, the lower one (the entry voxel is in layer 0, so that is toward it).
// It is only a target: reaching it is A*'s job. None when the column is outside the bounds or full.
std::optional<VoxelIndex> NearestFreeInColumn(const GridView& grid, int column_x, int column_y, int from_z,
                                              std::span<const VoxelIndex> temporary_obstacles);

}  // namespace si::search
