#pragma once
// A per-box submap (docs/caric-rules.md §16.3, §16.5): a voxel map in the box's frame rotated so
// that the principal axis is the local +z from the entry face to the exit face, padded by
// `submap_padding_voxels` on every side. Layers are the local z slices (layer 0 at the entry side);
// a team splits them into regions R_1..R_M, one per member.

#include <span>
#include <vector>

#include "map/box_axes.h"
#include "map/voxel_map.h"
#include "world/oriented_box.h"

namespace si::map {

// Layers [begin, end) of a submap.
struct LayerRange {
  int begin = 0;
  int end = 0;

  [[nodiscard]] int size() const { return end - begin; }
  [[nodiscard]] bool Contains(int layer) const { return layer >= begin && layer < end; }
  friend bool operator==(const LayerRange&, const LayerRange&) = default;
};

// The reference split: interval = floor(layer_count / region_count); region i is
// [i * interval, (i + 1) * interval), the last region also takes the remainder. With fewer layers
// than regions the first regions are empty and the last takes every layer. region_count >= 1 and
// layer_count >= 0, else SI_CHECK throws.
// `last_region_weight` in (0, 1]: the first regions get floor(layers / (M - 1 + w)) layers each, so that
// the last one is about w times as deep (1: the reference's rule above).
[[nodiscard]] std::vector<LayerRange> SplitLayersIntoRegions(int layer_count, int region_count,
                                                             double last_region_weight = 1.0);

// Regions balanced for when their members can start (not in the paper or the reference). The layers
// to inspect are first_layer, first_layer + stride, ... < layer_count ("stride layers"); member i can
// start after start_delays_layers[i] layer flights (a photographer waits for the explorer to map the
// bottom layer of its region and of those before it). Stride layers go one at a time to the member that
// would finish earliest (start delay + layers so far; ties to the lower index), so that everyone
// finishes about together, then each member gets a consecutive run of them in member order. Region i
// spans from its first stride layer to the next region's; the first starts at layer 0 and the last
// ends at layer_count. A member without a stride layer gets an empty range. start_delays_layers must
// not be empty, delays >= 0, stride >= 1, 0 <= first_layer, layer_count >= 0 (SI_CHECK).
[[nodiscard]] std::vector<LayerRange> SplitLayersByStartDelay(int layer_count, int first_layer, int stride,
                                                              std::span<const int> start_delays_layers);

// The submap frame of a box flown along box axis `axis` (0..2; a whole box's is its principal axis, a
// split part keeps the axis of the box it was cut from). Map axes in the world: z =
// AxisDirection_W(box, axis, reversed), x = the next box axis after that one (cyclically: x -> y -> z
// -> x), y = z cross x. The grid has ceil(side / voxel) + 2 * padding voxels per axis and is centred
// on the box centre.
[[nodiscard]] GridFrame SubmapGridFrame(const OrientedBox& box, int axis, bool reversed, const VoxelMapConfig& config);
// The same along the box's principal axis.
[[nodiscard]] GridFrame SubmapGridFrame(const OrientedBox& box, bool reversed, const VoxelMapConfig& config);

class Submap {
 public:
  // `reversed`: the team enters the box through the face on the positive side of its principal axis.
  // `axis`: the box axis flown (SubmapGridFrame).
  Submap(const OrientedBox& box, int axis, bool reversed, const VoxelMapConfig& config);
  // Flown along the box's principal axis.
  Submap(const OrientedBox& box, bool reversed, const VoxelMapConfig& config);

  [[nodiscard]] const OrientedBox& box() const { return box_; }
  [[nodiscard]] bool reversed() const { return reversed_; }
  [[nodiscard]] const VoxelMap& map() const { return map_; }
  [[nodiscard]] VoxelMap& map() { return map_; }
  // The world centres of the box's entry and exit faces (the p1, p2 of the task-area path).
  [[nodiscard]] const EntryExit& entry_exit() const { return entry_exit_; }

  [[nodiscard]] int LayerCount() const { return map_.dims().z; }
  [[nodiscard]] static int LayerOf(const VoxelIndex& v) { return v.z; }
  // The voxels of a layer in ascending VoxelIndex order (y, then x). 0 <= layer < LayerCount().
  [[nodiscard]] std::vector<VoxelIndex> VoxelsInLayer(int layer) const;
  // SplitLayersIntoRegions(LayerCount(), team_size, last_region_weight).
  [[nodiscard]] std::vector<LayerRange> Regions(int team_size, double last_region_weight = 1.0) const;

 private:
  OrientedBox box_;
  bool reversed_ = false;
  EntryExit entry_exit_;
  VoxelMap map_;
};

}  // namespace si::map
