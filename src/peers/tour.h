#pragma once
// The tour over frontier viewpoints (FUEL's global tour, simplified): an open path from the vehicle's
// position through every viewpoint, built greedily (nearest next) and improved by 2-opt. Costs are
// Euclidean distances.

#include <vector>

#include "core/math.h"

namespace si::peers {

// Length of start -> points[order[0]] -> points[order[1]] -> ...
double TourLength(const Vec3& start, const std::vector<Vec3>& points, const std::vector<int>& order);
// Nearest-neighbour order from `start` (ties: the lower index).
std::vector<int> GreedyTour(const Vec3& start, const std::vector<Vec3>& points);
// 2-opt on an open path with a fixed start: reverses segments while that shortens the tour (first
// improvement, at most max_passes passes). Never returns a longer tour.
std::vector<int> TwoOpt(const Vec3& start, const std::vector<Vec3>& points, std::vector<int> order,
                        int max_passes = 20);

}  // namespace si::peers
