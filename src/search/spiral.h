#pragma once
// The order in which transfer mode tries voxels of a submap layer as the entry voxel
// (docs/caric-rules.md §16.4): rings of growing Chebyshev distance around an origin voxel, each
// ring in a fixed order. A candidate that is occupied or that A* cannot reach is replaced by the
// next one; when a layer's candidates are used up, the caller moves on to the next layer (paper and
// reference).
//
// Ring r >= 1 around (cx, cy) starts at its (cx - r, cy - r) corner and runs counter-clockwise (seen
// from +z): along y = cy - r with x increasing, up x = cx + r, back along y = cy + r with x decreasing,
// down x = cx - r; voxels outside the bounds are skipped. Around (2, 2) ring 1 is
// (1,1) (2,1) (3,1) (3,2) (3,3) (2,3) (1,3) (1,2).

#include <vector>

#include "search/grid.h"

namespace si::search {

enum class EntryOrigin {
  kNearestVoxel,  // paper: the layer voxel nearest to the explorer
  kMinCorner,     // reference: the entry corner, read as the layer's (min x, min y) voxel
};

struct EntryOrderConfig {
  EntryOrigin origin = EntryOrigin::kNearestVoxel;
  // The largest ring tried per layer (ring 0 is the origin voxel itself). Negative: every ring until
  // the layer is covered (paper). The reference's "up to 3 rings" is read as rings 0..3.
  int max_ring = -1;

  // The reference implementation: from the entry corner, rings 0..3.
  static EntryOrderConfig Reference();
};

// The voxels of layer `layer_z` (within `bounds`, checked) ring by ring around (centre_x, centre_y),
// which are first clamped into the bounds; rings 0..max_ring (negative: all that meet the layer).
// Without a ring limit the result holds every voxel of the layer exactly once.
std::vector<VoxelIndex> RingOrder(const IndexBox& bounds, int layer_z, int centre_x, int centre_y, int max_ring);

// The entry candidates of layer `layer_z`: RingOrder around the origin the config asks for. `explorer`
// is the explorer's voxel in the submap's index space (it may lie outside the bounds); only its x and y
// matter, for kNearestVoxel.
std::vector<VoxelIndex> EntryCandidates(const IndexBox& bounds, int layer_z, const VoxelIndex& explorer,
                                        const EntryOrderConfig& config);

}  // namespace si::search
