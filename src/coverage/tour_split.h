#pragma once
// Sharing one team's views among its members: one open tour through every view (nearest neighbour,
// improved by 2-opt and or-opt), cut into consecutive pieces of about equal cost, and the assignment of pieces to
// members that minimises the longest member's time (its flight to the piece included). Costs are
// seconds: straight-line distance over the speed plus a dwell per view.

#include <span>
#include <vector>

#include "core/math.h"

namespace si::coverage {

struct TourCost {
  double speed_mps = 3.0;
  double dwell_s = 1.0;  // per stop: slowing down, aiming, holding
};

// 2-opt and or-opt (single stops moved) in turn on an open tour from `start` until neither shortens it.
// Never returns a longer tour.
std::vector<int> ImproveTour(const Vec3& start, std::span<const Vec3> stops, std::vector<int> order);

// The cost of flying from `from` through stops[order[0]], stops[order[1]], ...
double PathCost(const Vec3& from, std::span<const Vec3> stops, std::span<const int> order, const TourCost& cost);

// The tour from `start` cut into `parts` pieces (parts >= 1; some may be empty when there are fewer
// stops): cut points chosen greedily so that each piece's own cost is about total / parts.
std::vector<std::vector<int>> SplitTour(const Vec3& start, std::span<const Vec3> stops, int parts, const TourCost& cost);

// part_of_member[m]: the piece member m flies, minimising the largest approach + piece cost over the
// members (every permutation: at most 7 members). pieces.size() == member_starts.size().
std::vector<int> AssignPieces(std::span<const Vec3> member_starts, std::span<const Vec3> stops,
                              const std::vector<std::vector<int>>& pieces, const TourCost& cost);

}  // namespace si::coverage
