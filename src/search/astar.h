#pragma once
// 26-connected A* over voxels (docs/caric-rules.md §16.4, §16.6, §16.7): transfer between boxes on
// the global map, flights to targets inside a submap, the long return home.
//
// Costs and ties. Step costs and the heuristic are turned into integers (units of 2^-20 of a config
// cost unit) before the search, so that f = g + h is exact: in free space the octile heuristic then
// makes every voxel of every optimal path tie exactly, and the tie-break on larger g dives straight
// to the goal (about one expansion per path voxel) instead of wandering among floating-point noise.
// The open set is a binary heap ordered by smaller f, then larger g (the deeper voxel, nearer the goal),
// then smaller VoxelIndex (z, y, x): a strict total order, so the result is deterministic whatever the
// neighbour order or the standard library. Voxels are never reopened: with the consistent octile
// heuristic that keeps the path optimal (up to the 2^-20 rounding of the step costs); with the
// reference heuristic the path is valid but may be longer than optimal.
//
// Blocked voxels. Outside the grid's bounds, `GridView::blocked`, and the temporary obstacles (other
// vehicles' current and next voxels, given per query) cannot be entered. A blocked goal and a start
// outside the bounds or blocked in the grid are reported as their own statuses, so that the caller
// decides (pick another goal, step out of an occupied voxel first). The temporary obstacles do not
// apply to the start: a vehicle must be able to plan its way out of a voxel another one is about to
// enter.

#include <cstdint>
#include <numbers>
#include <span>
#include <vector>

#include "core/error.h"
#include "search/grid.h"

namespace si::search {

enum class AStarHeuristic {
  // Exact free-space cost of the 26-connected moves: with |d| sorted a >= b >= c,
  // c * corner + (b - c) * edge + (a - b) * face. Admissible and consistent when
  // face <= edge <= corner, edge <= 2 face and corner <= face + edge (Validate checks it).
  kOctile,
  // face cost x Manhattan distance: the reference's 10 x Manhattan. It overestimates any diagonal
  // move (a corner move costs 17, the heuristic drops by 30), so it is inadmissible: a greedy,
  // weighted search that expands fewer voxels and may return a longer path.
  kManhattan,
};

struct AStarConfig {
  // Cost of one step by the number of axes it changes: face (1), edge (2), corner (3). Any unit;
  // AStarResult::cost comes in the same unit. Paper: the Euclidean step lengths in voxels.
  double face_step_cost = 1.0;
  double edge_step_cost = std::numbers::sqrt2;
  double corner_step_cost = std::numbers::sqrt3;
  AStarHeuristic heuristic = AStarHeuristic::kOctile;
  // Voxels taken from the open set and expanded before giving up. The paper gives none; this is the
  // reference's transfer-mode limit, and its return home uses 50,000. It bounds the time of a replan.
  int max_expansions = 1000;
  // A diagonal step may pass between blocked voxels (the paper and the reference: yes). When false,
  // an edge or corner step needs every voxel it passes by free too: those reached by changing a
  // non-empty proper subset of its axes (2 for an edge step, 6 for a corner step). Temporary
  // obstacles do not count here (they are vehicles, not walls).
  bool allow_corner_cutting = true;

  // The reference implementation: integer costs 10 / 14 / 17, heuristic 10 x Manhattan, 1000 expansions.
  static AStarConfig Reference();
  [[nodiscard]] Status Validate() const;
};

enum class SearchStatus {
  kFound,
  kNoPath,        // every voxel reachable from the start was expanded without reaching the goal
  kLimitReached,  // max_expansions expansions without reaching the goal
  kStartBlocked,  // the start is outside the bounds or blocked in the grid
  kGoalBlocked,   // the goal is outside the bounds, blocked in the grid or a temporary obstacle
};
const char* SearchStatusName(SearchStatus status);

struct AStarResult {
  SearchStatus status = SearchStatus::kNoPath;
  std::vector<VoxelIndex> path;  // start..goal (both included) when found, else empty
  double cost = 0.0;             // sum of the configured step costs along the path
  int expansions = 0;
};

// `config` must be valid (checked) and `grid.blocked` set. start == goal (free) gives a one-voxel path.
AStarResult FindPath(const GridView& grid, const VoxelIndex& start, const VoxelIndex& goal,
                     std::span<const VoxelIndex> temporary_obstacles, const AStarConfig& config);

// Sum of the step costs of consecutive voxels of `path` (each step must be to one of the 26 neighbours,
// checked).
double PathCost(std::span<const VoxelIndex> path, const AStarConfig& config);

}  // namespace si::search
