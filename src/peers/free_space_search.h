#pragma once
// Breadth-first searches over a peer's map (26-connected, a fixed neighbour order, so results are
// deterministic): the way out of the clearance zone, and how near a goal the known free space reaches.

#include <functional>
#include <optional>
#include <vector>

#include "peers/frontier_map.h"

namespace si::peers {

using VoxelTest = std::function<bool(const VoxelIndex&)>;

// The shortest path (in steps) from `start` through voxels `passable` accepts to the first voxel `goal`
// accepts, both ends included; none when no such voxel is within max_expansions expansions. `start`
// itself need not be passable.
std::optional<std::vector<VoxelIndex>> BreadthFirstPath(const FrontierMap& map, const VoxelIndex& start,
                                                        const VoxelTest& passable, const VoxelTest& goal,
                                                        int max_expansions);

// Of the voxels reachable from `start` through `passable` ones (within max_expansions) that `eligible`
// accepts (all, when empty), the one whose centre is nearest to `target_m` (ties: the first reached).
// `start` when it is eligible and no eligible voxel is nearer, or when none is eligible.
VoxelIndex NearestReachable(const FrontierMap& map, const VoxelIndex& start, const VoxelTest& passable,
                            const Vec3& target_m, int max_expansions, const VoxelTest& eligible = {});

// The in-scope unknown voxel nearest to `at_m` (ties: the first in z, y, x order) whose centre is at least
// `radius_m` from every point of `avoid_m`; none when there is no such voxel.
std::optional<VoxelIndex> NearestUnknownInScope(const FrontierMap& map, const Vec3& at_m,
                                                const std::vector<Vec3>& avoid_m, double radius_m);

}  // namespace si::peers
