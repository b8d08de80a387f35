#include "search/astar.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <queue>
#include <sstream>
#include <unordered_map>

#include "core/check.h"
#include "search/fixed_cost.h"

namespace si::search {
namespace {

using detail::FixedCost;

// 1 for a face step, 2 for an edge step, 3 for a corner step.
int AxesChanged(const VoxelIndex& step) {
  return static_cast<int>(step.x != 0) + static_cast<int>(step.y != 0) + static_cast<int>(step.z != 0);
}

bool IsNeighbourStep(const VoxelIndex& step) {
  return std::abs(step.x) <= 1 && std::abs(step.y) <= 1 && std::abs(step.z) <= 1 && AxesChanged(step) > 0;
}

struct FixedCosts {
  explicit FixedCosts(const AStarConfig& config)
      : face(detail::ToFixedCost(config.face_step_cost)),
        edge(detail::ToFixedCost(config.edge_step_cost)),
        corner(detail::ToFixedCost(config.corner_step_cost)),
        heuristic(config.heuristic) {}

  [[nodiscard]] FixedCost Step(const VoxelIndex& step) const {
    const int axes = AxesChanged(step);
    return axes == 1 ? face : (axes == 2 ? edge : corner);
  }

  [[nodiscard]] FixedCost Heuristic(const VoxelIndex& from, const VoxelIndex& goal) const {
    std::array<FixedCost, 3> d = {std::abs(goal.x - from.x), std::abs(goal.y - from.y), std::abs(goal.z - from.z)};
    if (heuristic == AStarHeuristic::kManhattan) return face * (d[0] + d[1] + d[2]);
    std::sort(d.begin(), d.end(), [](FixedCost a, FixedCost b) { return a > b; });
    return d[2] * corner + (d[1] - d[2]) * edge + (d[0] - d[1]) * face;
  }

  FixedCost face;
  FixedCost edge;
  FixedCost corner;
  AStarHeuristic heuristic;
};

// True when a diagonal step from `from` passes by a blocked voxel (or one outside the bounds): one
// reached by changing only some of the step's axes.
bool CutsACorner(const GridView& grid, const VoxelIndex& from, const VoxelIndex& step) {
  if (AxesChanged(step) < 2) return false;
  for (int mask = 1; mask < 7; ++mask) {
    const VoxelIndex partial{(mask & 1) != 0 ? step.x : 0, (mask & 2) != 0 ? step.y : 0, (mask & 4) != 0 ? step.z : 0};
    if (partial == step || AxesChanged(partial) == 0) continue;
    const VoxelIndex v = from + partial;
    if (!grid.bounds.Contains(v) || grid.blocked(v)) return true;
  }
  return false;
}

struct OpenEntry {
  FixedCost f;
  FixedCost g;
  VoxelIndex voxel;
};

// std::priority_queue pops its largest element; "a < b" here means a is popped after b.
struct PoppedAfter {
  bool operator()(const OpenEntry& a, const OpenEntry& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (a.g != b.g) return a.g < b.g;
    return b.voxel < a.voxel;
  }
};

struct NodeRecord {
  FixedCost g = 0;
  VoxelIndex parent;
  // Expanded, or found blocked when first seen: either way never entered (again). Caching the blocked
  // test keeps map look-ups at one per voxel seen.
  bool closed = false;
};

}  // namespace

AStarConfig AStarConfig::Reference() {
  AStarConfig config;
  config.face_step_cost = 10.0;
  config.edge_step_cost = 14.0;
  config.corner_step_cost = 17.0;
  config.heuristic = AStarHeuristic::kManhattan;
  config.max_expansions = 1000;
  return config;
}

Status AStarConfig::Validate() const {
  std::ostringstream s;
  s << "A*: ";
  // The lower bound keeps the 2^-20 rounding of the costs negligible, the upper one the sums in range.
  for (const double cost : {face_step_cost, edge_step_cost, corner_step_cost}) {
    if (!(cost >= 1e-3 && cost <= 1e6)) {
      s << "step costs must be in [1e-3, 1e6], got " << cost;
      return Error{s.str()};
    }
  }
  if (max_expansions <= 0) {
    s << "max_expansions must be positive, got " << max_expansions;
    return Error{s.str()};
  }
  if (heuristic == AStarHeuristic::kOctile) {
    // Checked on the integer costs the search uses, so that consistency holds exactly.
    const FixedCosts q(*this);
    if (!(q.face <= q.edge && q.edge <= q.corner && q.edge <= 2 * q.face && q.corner <= q.face + q.edge)) {
      s << "the octile heuristic needs face <= edge <= corner, edge <= 2 face and corner <= face + edge, got "
        << face_step_cost << " / " << edge_step_cost << " / " << corner_step_cost;
      return Error{s.str()};
    }
  }
  return Ok{};
}

const char* SearchStatusName(SearchStatus status) {
  switch (status) {
    case SearchStatus::kFound:
      return "found";
    case SearchStatus::kNoPath:
      return "no path";
    case SearchStatus::kLimitReached:
      return "expansion limit reached";
    case SearchStatus::kStartBlocked:
      return "start blocked";
    case SearchStatus::kGoalBlocked:
      return "goal blocked";
  }
  return "?";
}

double PathCost(std::span<const VoxelIndex> path, const AStarConfig& config) {
  double cost = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const VoxelIndex step = path[i] - path[i - 1];
    SI_CHECK(IsNeighbourStep(step), "consecutive path voxels must be neighbours");
    const int axes = AxesChanged(step);
    cost += axes == 1 ? config.face_step_cost : (axes == 2 ? config.edge_step_cost : config.corner_step_cost);
  }
  return cost;
}

AStarResult FindPath(const GridView& grid, const VoxelIndex& start, const VoxelIndex& goal,
                     std::span<const VoxelIndex> temporary_obstacles, const AStarConfig& config) {
  SI_CHECK(grid.blocked != nullptr, "the grid needs a blocked test");
  const Status valid = config.Validate();
  SI_CHECK(valid.ok(), valid.ok() ? "" : valid.error().message);

  AStarResult result;
  if (!grid.bounds.Contains(start) || grid.blocked(start)) {
    result.status = SearchStatus::kStartBlocked;
    return result;
  }
  const VoxelSet temporary(temporary_obstacles);
  if (!grid.bounds.Contains(goal) || grid.blocked(goal) || temporary.Contains(goal)) {
    result.status = SearchStatus::kGoalBlocked;
    return result;
  }

  const FixedCosts costs(config);
  // Keyed by voxel rather than a dense array over the bounds: the global map has ~2 million voxels and
  // a query touches a few tens of thousands. Only looked up, never iterated, so its order is harmless.
  std::unordered_map<VoxelIndex, NodeRecord, map::VoxelIndexHash> nodes;
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, PoppedAfter> open;
  nodes.emplace(start, NodeRecord{0, start, false});
  open.push({costs.Heuristic(start, goal), 0, start});

  while (!open.empty()) {
    const OpenEntry entry = open.top();
    open.pop();
    NodeRecord& node = nodes.find(entry.voxel)->second;
    if (node.closed || entry.g != node.g) continue;  // superseded by a cheaper entry of the same voxel

    if (entry.voxel == goal) {
      for (VoxelIndex v = goal; !(v == start); v = nodes.find(v)->second.parent) result.path.push_back(v);
      result.path.push_back(start);
      std::reverse(result.path.begin(), result.path.end());
      result.cost = PathCost(result.path, config);
      result.status = SearchStatus::kFound;
      return result;
    }
    if (result.expansions >= config.max_expansions) {
      result.status = SearchStatus::kLimitReached;
      return result;
    }
    node.closed = true;
    ++result.expansions;

    for (const VoxelIndex& step : map::AllNeighbours()) {
      const VoxelIndex next = entry.voxel + step;
      if (!grid.bounds.Contains(next) || temporary.Contains(next)) continue;
      if (!config.allow_corner_cutting && CutsACorner(grid, entry.voxel, step)) continue;
      if (grid.step_blocked && grid.step_blocked(entry.voxel, next)) continue;
      const FixedCost g = entry.g + costs.Step(step);
      const auto [it, inserted] = nodes.try_emplace(next, NodeRecord{g, entry.voxel, false});
      NodeRecord& record = it->second;
      if (inserted) {
        if (grid.blocked(next)) {
          record.closed = true;
          continue;
        }
      } else {
        if (record.closed || g >= record.g) continue;
        record.g = g;
        record.parent = entry.voxel;
      }
      open.push({g + costs.Heuristic(next, goal), g, next});
    }
  }
  result.status = SearchStatus::kNoPath;
  return result;
}

}  // namespace si::search
