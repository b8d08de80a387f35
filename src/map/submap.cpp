#include "map/submap.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace si::map {

std::vector<LayerRange> SplitLayersIntoRegions(int layer_count, int region_count, double last_region_weight) {
  SI_CHECK(region_count >= 1, "a team has at least one member");
  SI_CHECK(layer_count >= 0, "layer_count must be >= 0");
  SI_CHECK(last_region_weight > 0.0 && last_region_weight <= 1.0, "last_region_weight must be in (0, 1]");
  // With weight 1 this is exactly floor(layers / M); the division is done in integers then.
  const int interval = last_region_weight == 1.0
                           ? layer_count / region_count
                           : static_cast<int>(std::floor(layer_count / (region_count - 1 + last_region_weight)));
  std::vector<LayerRange> regions;
  regions.reserve(static_cast<std::size_t>(region_count));
  for (int i = 0; i < region_count; ++i) {
    regions.push_back({i * interval, i + 1 == region_count ? layer_count : (i + 1) * interval});
  }
  return regions;
}

std::vector<LayerRange> SplitLayersByStartDelay(int layer_count, int first_layer, int stride,
                                                std::span<const int> start_delays_layers) {
  SI_CHECK(!start_delays_layers.empty(), "a team has at least one member");
  SI_CHECK(stride >= 1 && first_layer >= 0 && layer_count >= 0, "bad stride, first layer or layer count");
  const std::size_t members = start_delays_layers.size();
  std::vector<int> finish(start_delays_layers.begin(), start_delays_layers.end());
  for (int d : finish) SI_CHECK(d >= 0, "start delays must be >= 0");
  const int stride_layers = layer_count > first_layer ? (layer_count - first_layer + stride - 1) / stride : 0;
  std::vector<int> counts(members, 0);
  for (int k = 0; k < stride_layers; ++k) {
    const std::size_t i =
        static_cast<std::size_t>(std::min_element(finish.begin(), finish.end()) - finish.begin());  // first minimum
    ++counts[i];
    ++finish[i];
  }
  std::vector<LayerRange> regions;
  regions.reserve(members);
  int next = 0;  // the next stride layer to hand out
  for (std::size_t i = 0; i < members; ++i) {
    const int begin = i == 0 ? 0 : std::min(layer_count, first_layer + stride * next);
    next += counts[i];
    const int end = i + 1 == members ? layer_count : std::min(layer_count, first_layer + stride * next);
    regions.push_back({begin, std::max(begin, end)});
  }
  return regions;
}

GridFrame SubmapGridFrame(const OrientedBox& box, bool reversed, const VoxelMapConfig& config) {
  return SubmapGridFrame(box, PrincipalAxis(box), reversed, config);
}

GridFrame SubmapGridFrame(const OrientedBox& box, int axis, bool reversed, const VoxelMapConfig& config) {
  SI_CHECK(axis >= 0 && axis <= 2, "a box axis is 0, 1 or 2");
  const int principal = axis;
  const int next = (principal + 1) % 3;
  const int last = (principal + 2) % 3;
  GridFrame frame;
  frame.R_world_map.col(2) = AxisDirection_W(box, axis, reversed);
  frame.R_world_map.col(0) = box.R_world_box.col(next);
  frame.R_world_map.col(1) = frame.R_world_map.col(2).cross(frame.R_world_map.col(0));
  const Vec3 sides_M_m(box.size_m[next], box.size_m[last], box.size_m[principal]);
  const auto voxels = [&](double side_m) {
    return static_cast<int>(std::ceil(side_m / config.voxel_size_m - 1e-9)) + 2 * config.submap_padding_voxels;
  };
  frame.dims_voxels = {voxels(sides_M_m.x()), voxels(sides_M_m.y()), voxels(sides_M_m.z())};
  const Vec3 grid_extent_M_m =
      Vec3(frame.dims_voxels.x, frame.dims_voxels.y, frame.dims_voxels.z) * config.voxel_size_m;
  frame.p_world_map_m = box.center_m - frame.R_world_map * (0.5 * grid_extent_M_m);
  return frame;
}

Submap::Submap(const OrientedBox& box, int axis, bool reversed, const VoxelMapConfig& config)
    : box_(box),
      reversed_(reversed),
      entry_exit_(EntryExitAlong(box, axis, reversed)),
      map_(config, SubmapGridFrame(box, axis, reversed, config)) {}

Submap::Submap(const OrientedBox& box, bool reversed, const VoxelMapConfig& config)
    : Submap(box, PrincipalAxis(box), reversed, config) {}

std::vector<VoxelIndex> Submap::VoxelsInLayer(int layer) const {
  SI_CHECK(layer >= 0 && layer < LayerCount(), "layer outside the submap");
  std::vector<VoxelIndex> voxels;
  voxels.reserve(static_cast<std::size_t>(map_.dims().x) * static_cast<std::size_t>(map_.dims().y));
  for (int y = 0; y < map_.dims().y; ++y) {
    for (int x = 0; x < map_.dims().x; ++x) voxels.push_back({x, y, layer});
  }
  return voxels;
}

std::vector<LayerRange> Submap::Regions(int team_size, double last_region_weight) const {
  return SplitLayersIntoRegions(LayerCount(), team_size, last_region_weight);
}

}  // namespace si::map
