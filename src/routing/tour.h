#pragma once
// Route solvers every strategy may use: an open tour from a start through every point (FUEL's global
// tour over frontier viewpoints, simplified), built greedily (nearest next) and improved by 2-opt. Costs
// are Euclidean distances. The peers tour their viewpoints with it; coverage builds its team tours on
// it (coverage/tour_split.h: or-opt, the cut into pieces and their assignment).

#include <vector>

#include "core/math.h"

namespace si::routing {

// Length of start -> points[order[0]] -> points[order[1]] -> ...
double TourLength(const Vec3& start, const std::vector<Vec3>& points, const std::vector<int>& order);
// Nearest-neighbour order from `start` (ties: the lower index).
std::vector<int> GreedyTour(const Vec3& start, const std::vector<Vec3>& points);
// 2-opt on an open path with a fixed start: reverses segments while that shortens the tour (first
// improvement, at most max_passes passes). Never returns a longer tour.
std::vector<int> TwoOpt(const Vec3& start, const std::vector<Vec3>& points, std::vector<int> order,
                        int max_passes = 20);

}  // namespace si::routing
