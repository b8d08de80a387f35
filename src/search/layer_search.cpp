#include "search/layer_search.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <numbers>
#include <queue>

#include "core/check.h"
#include "search/fixed_cost.h"

namespace si::search {
namespace {

using detail::FixedCost;

struct InLayerStep {
  int dx;
  int dy;
  bool diagonal;
};

constexpr std::array<InLayerStep, 8> kInLayerSteps = {{{1, 0, false},
                                                       {-1, 0, false},
                                                       {0, 1, false},
                                                       {0, -1, false},
                                                       {1, 1, true},
                                                       {1, -1, true},
                                                       {-1, 1, true},
                                                       {-1, -1, true}}};

enum class CellState : std::uint8_t { kUnseen, kOpen, kSettled, kBlocked };

struct Cell {
  FixedCost distance = 0;
  int parent = -1;  // cell index
  CellState state = CellState::kUnseen;
};

struct LayerOpenEntry {
  FixedCost distance;
  VoxelIndex voxel;
};

// std::priority_queue pops its largest element; "a < b" here means a is popped after b.
struct LayerPoppedAfter {
  bool operator()(const LayerOpenEntry& a, const LayerOpenEntry& b) const {
    if (a.distance != b.distance) return a.distance > b.distance;
    return b.voxel < a.voxel;
  }
};

// The layer's cells in a dense array: a layer is a few thousand voxels, cheaper to allocate than to hash.
class LayerCells {
 public:
  LayerCells(const IndexBox& bounds, int layer_z)
      : min_x_(bounds.min.x),
        min_y_(bounds.min.y),
        width_(bounds.max.x - bounds.min.x + 1),
        layer_z_(layer_z),
        cells_(static_cast<std::size_t>(width_) * static_cast<std::size_t>(bounds.max.y - bounds.min.y + 1)) {}

  [[nodiscard]] int IndexOf(const VoxelIndex& v) const { return (v.y - min_y_) * width_ + (v.x - min_x_); }
  [[nodiscard]] VoxelIndex VoxelOf(int index) const {
    return {min_x_ + index % width_, min_y_ + index / width_, layer_z_};
  }
  Cell& operator[](int index) { return cells_[static_cast<std::size_t>(index)]; }

 private:
  int min_x_;
  int min_y_;
  int width_;
  int layer_z_;
  std::vector<Cell> cells_;
};

double StepLength(const VoxelIndex& a, const VoxelIndex& b) {
  return (a.x != b.x && a.y != b.y) ? std::numbers::sqrt2 : 1.0;
}

}  // namespace

LayerSearchConfig LayerSearchConfig::Reference() {
  LayerSearchConfig config;
  config.metric = LayerMetric::kUnitFace4;
  return config;
}

const char* LayerSearchStatusName(LayerSearchStatus status) {
  switch (status) {
    case LayerSearchStatus::kFound:
      return "found";
    case LayerSearchStatus::kNoTarget:
      return "no target";
    case LayerSearchStatus::kStartBlocked:
      return "start blocked";
    case LayerSearchStatus::kStartOutsideLayer:
      return "start outside the layer";
  }
  return "?";
}

LayerSearchResult NearestInLayer(const GridView& grid, const VoxelIndex& start, int layer_z,
                                 const VoxelPredicate& is_target, std::span<const VoxelIndex> temporary_obstacles,
                                 const LayerSearchConfig& config) {
  SI_CHECK(grid.blocked != nullptr, "the grid needs a blocked test");
  SI_CHECK(is_target != nullptr, "the layer search needs a target predicate");

  LayerSearchResult result;
  if (start.z != layer_z || !grid.bounds.Contains(start)) {
    result.status = LayerSearchStatus::kStartOutsideLayer;
    return result;
  }
  if (grid.blocked(start)) {
    result.status = LayerSearchStatus::kStartBlocked;
    return result;
  }

  const VoxelSet temporary(temporary_obstacles);
  const std::size_t step_count = config.metric == LayerMetric::kEuclidean8 ? 8 : 4;
  const FixedCost face_cost = detail::ToFixedCost(1.0);
  const FixedCost diagonal_cost = detail::ToFixedCost(std::numbers::sqrt2);

  LayerCells cells(grid.bounds, layer_z);
  std::priority_queue<LayerOpenEntry, std::vector<LayerOpenEntry>, LayerPoppedAfter> open;
  const int start_index = cells.IndexOf(start);
  cells[start_index] = Cell{0, -1, CellState::kOpen};
  open.push({0, start});

  while (!open.empty()) {
    const LayerOpenEntry entry = open.top();
    open.pop();
    const int index = cells.IndexOf(entry.voxel);
    Cell& cell = cells[index];
    if (cell.state == CellState::kSettled || entry.distance != cell.distance) continue;  // superseded
    cell.state = CellState::kSettled;
    ++result.settled;

    if (is_target(entry.voxel)) {
      for (int i = index; i != -1; i = cells[i].parent) result.path.push_back(cells.VoxelOf(i));
      std::reverse(result.path.begin(), result.path.end());
      for (std::size_t i = 1; i < result.path.size(); ++i)
        result.length += StepLength(result.path[i - 1], result.path[i]);
      result.target = entry.voxel;
      result.status = LayerSearchStatus::kFound;
      return result;
    }

    for (std::size_t s = 0; s < step_count; ++s) {
      const InLayerStep& step = kInLayerSteps[s];
      const VoxelIndex next{entry.voxel.x + step.dx, entry.voxel.y + step.dy, layer_z};
      if (!grid.bounds.Contains(next) || temporary.Contains(next)) continue;
      if (step.diagonal && !config.allow_corner_cutting) {
        const VoxelIndex side_x{entry.voxel.x + step.dx, entry.voxel.y, layer_z};
        const VoxelIndex side_y{entry.voxel.x, entry.voxel.y + step.dy, layer_z};
        if (grid.blocked(side_x) || grid.blocked(side_y)) continue;
      }
      const int next_index = cells.IndexOf(next);
      Cell& next_cell = cells[next_index];
      if (next_cell.state == CellState::kSettled || next_cell.state == CellState::kBlocked) continue;
      if (next_cell.state == CellState::kUnseen && grid.blocked(next)) {
        next_cell.state = CellState::kBlocked;  // one map look-up per voxel
        continue;
      }
      const FixedCost distance = entry.distance + (step.diagonal ? diagonal_cost : face_cost);
      if (next_cell.state == CellState::kOpen && distance >= next_cell.distance) continue;
      next_cell = Cell{distance, index, CellState::kOpen};
      open.push({distance, next});
    }
  }
  result.status = LayerSearchStatus::kNoTarget;
  return result;
}

bool OnLayerBoundary(const IndexBox& bounds, const VoxelIndex& v) {
  return v.x == bounds.min.x || v.x == bounds.max.x || v.y == bounds.min.y || v.y == bounds.max.y;
}

LayerSearchResult NearestOnLayerBoundary(const GridView& grid, const VoxelIndex& start, int layer_z,
                                         const VoxelPredicate& is_unvisited,
                                         std::span<const VoxelIndex> temporary_obstacles,
                                         const LayerSearchConfig& config) {
  SI_CHECK(is_unvisited != nullptr, "the boundary search needs an unvisited predicate");
  const IndexBox bounds = grid.bounds;
  return NearestInLayer(
      grid, start, layer_z, [&](const VoxelIndex& v) { return OnLayerBoundary(bounds, v) && is_unvisited(v); },
      temporary_obstacles, config);
}

std::optional<VoxelIndex> NearestFreeInColumn(const GridView& grid, int column_x, int column_y, int from_z,
                                              std::span<const VoxelIndex> temporary_obstacles) {
  SI_CHECK(grid.blocked != nullptr, "the grid needs a blocked test");
  const IndexBox& b = grid.bounds;
  if (column_x < b.min.x || column_x > b.max.x || column_y < b.min.y || column_y > b.max.y || b.Empty()) {
    return std::nullopt;
  }
  const VoxelSet temporary(temporary_obstacles);
  const auto free = [&](int z) {
    const VoxelIndex v{column_x, column_y, z};
    return b.Contains(v) && !temporary.Contains(v) && !grid.blocked(v);
  };
  // Outward from from_z, the lower candidate first at each distance, until both ends of the column.
  const int reach = std::max(std::abs(from_z - b.min.z), std::abs(from_z - b.max.z));
  for (int d = 0; d <= reach; ++d) {
    if (free(from_z - d)) return VoxelIndex{column_x, column_y, from_z - d};
    if (d > 0 && free(from_z + d)) return VoxelIndex{column_x, column_y, from_z + d};
  }
  return std::nullopt;
}

}  // namespace si::search
