#include "search/spiral.h"

#include <algorithm>

#include "core/check.h"

namespace si::search {

EntryOrderConfig EntryOrderConfig::Reference() {
  EntryOrderConfig config;
  config.origin = EntryOrigin::kMinCorner;
  config.max_ring = 3;
  return config;
}

std::vector<VoxelIndex> RingOrder(const IndexBox& bounds, int layer_z, int centre_x, int centre_y, int max_ring) {
  SI_CHECK(!bounds.Empty(), "the ring order needs a non-empty box");
  SI_CHECK(layer_z >= bounds.min.z && layer_z <= bounds.max.z, "the layer must be inside the bounds");
  const int cx = std::clamp(centre_x, bounds.min.x, bounds.max.x);
  const int cy = std::clamp(centre_y, bounds.min.y, bounds.max.y);
  // Beyond this ring no voxel of the layer is left.
  const int covering_ring = std::max({cx - bounds.min.x, bounds.max.x - cx, cy - bounds.min.y, bounds.max.y - cy});
  const int last_ring = max_ring < 0 ? covering_ring : std::min(max_ring, covering_ring);

  std::vector<VoxelIndex> order;
  const auto add = [&](int x, int y) {
    const VoxelIndex v{x, y, layer_z};
    if (bounds.Contains(v)) order.push_back(v);
  };
  add(cx, cy);
  for (int r = 1; r <= last_ring; ++r) {
    for (int x = cx - r; x <= cx + r; ++x) add(x, cy - r);
    for (int y = cy - r + 1; y <= cy + r; ++y) add(cx + r, y);
    for (int x = cx + r - 1; x >= cx - r; --x) add(x, cy + r);
    for (int y = cy + r - 1; y > cy - r; --y) add(cx - r, y);
  }
  return order;
}

std::vector<VoxelIndex> EntryCandidates(const IndexBox& bounds, int layer_z, const VoxelIndex& explorer,
                                        const EntryOrderConfig& config) {
  if (config.origin == EntryOrigin::kMinCorner) {
    return RingOrder(bounds, layer_z, bounds.min.x, bounds.min.y, config.max_ring);
  }
  return RingOrder(bounds, layer_z, explorer.x, explorer.y, config.max_ring);
}

}  // namespace si::search
