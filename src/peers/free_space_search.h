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
// `start` when no eligible voxel is nearer than it.
VoxelIndex NearestReachable(const FrontierMap& map, const VoxelIndex& start, const VoxelTest& passable,
                            const Vec3& target_m, int max_expansions, const VoxelTest& eligible = {});

}  // namespace si::peers
