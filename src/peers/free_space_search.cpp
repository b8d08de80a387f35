#include "peers/free_space_search.h"

#include <algorithm>
#include <deque>
#include <limits>
#include <unordered_map>

namespace si::peers {
namespace {

// Breadth-first from `start`; `visit(v)` for every voxel reached (start first) returns true to stop.
// Returns the parents of the reached voxels (linear index -> parent's; the start maps to itself).
std::unordered_map<std::int64_t, std::int64_t> Search(const FrontierMap& map, const VoxelIndex& start,
                                                      const VoxelTest& passable, int max_expansions,
                                                      const std::function<bool(const VoxelIndex&)>& visit) {
  std::unordered_map<std::int64_t, std::int64_t> parent;
  if (!map.InBounds(start)) return parent;
  std::deque<VoxelIndex> open{start};
  parent.emplace(map.Linear(start), map.Linear(start));
  int expansions = 0;
  while (!open.empty() && expansions < max_expansions) {
    const VoxelIndex v = open.front();
    open.pop_front();
    ++expansions;
    if (visit(v)) break;
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          const VoxelIndex n{v.x + dx, v.y + dy, v.z + dz};
          if (!map.InBounds(n) || !passable(n)) continue;
          if (parent.emplace(map.Linear(n), map.Linear(v)).second) open.push_back(n);
        }
      }
    }
  }
  return parent;
}

std::vector<VoxelIndex> Unwind(const FrontierMap& map, const std::unordered_map<std::int64_t, std::int64_t>& parent,
                               const VoxelIndex& end) {
  std::vector<VoxelIndex> path{end};
  std::int64_t i = map.Linear(end);
  while (parent.at(i) != i) {
    i = parent.at(i);
    path.push_back(map.FromLinear(i));
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

std::optional<std::vector<VoxelIndex>> BreadthFirstPath(const FrontierMap& map, const VoxelIndex& start,
                                                        const VoxelTest& passable, const VoxelTest& goal,
                                                        int max_expansions) {
  std::optional<VoxelIndex> found;
  const auto parent = Search(map, start, passable, max_expansions, [&](const VoxelIndex& v) {
    if (goal(v)) found = v;
    return found.has_value();
  });
  if (!found) return std::nullopt;
  return Unwind(map, parent, *found);
}

VoxelIndex NearestReachable(const FrontierMap& map, const VoxelIndex& start, const VoxelTest& passable,
                            const Vec3& target_m, int max_expansions, const VoxelTest& eligible) {
  VoxelIndex best = start;
  double best_d2 = eligible && !eligible(start) ? std::numeric_limits<double>::infinity()
                                                : (map.Center(start) - target_m).squaredNorm();
  Search(map, start, passable, max_expansions, [&](const VoxelIndex& v) {
    const double d2 = (map.Center(v) - target_m).squaredNorm();
    if (d2 < best_d2 && (!eligible || eligible(v))) {
      best = v;
      best_d2 = d2;
    }
    return false;
  });
  return best;
}

std::optional<VoxelIndex> NearestUnknownInScope(const FrontierMap& map, const Vec3& at_m,
                                                const std::vector<Vec3>& avoid_m, double radius_m) {
  std::optional<VoxelIndex> best;
  double best_d2 = 0.0;
  const VoxelIndex& d = map.dims();
  for (int z = 0; z < d.z; ++z) {
    for (int y = 0; y < d.y; ++y) {
      for (int x = 0; x < d.x; ++x) {
        const VoxelIndex v{x, y, z};
        if (!map.InScope(v) || map.At(v) != VoxelState::kUnknown) continue;
        const Vec3 c = map.Center(v);
        const double d2 = (c - at_m).squaredNorm();
        if (best && d2 >= best_d2) continue;
        if (std::any_of(avoid_m.begin(), avoid_m.end(), [&](const Vec3& p) { return (c - p).norm() < radius_m; }))
          continue;
        best = v;
        best_d2 = d2;
      }
    }
  }
  return best;
}

}  // namespace si::peers
