#include "coverage/tour_split.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "core/check.h"
#include "peers/tour.h"

namespace si::coverage {

double PathCost(const Vec3& from, std::span<const Vec3> stops, std::span<const int> order, const TourCost& cost) {
  double t = 0.0;
  Vec3 at = from;
  for (const int i : order) {
    const Vec3& next = stops[static_cast<std::size_t>(i)];
    t += (next - at).norm() / cost.speed_mps + cost.dwell_s;
    at = next;
  }
  return t;
}

std::vector<std::vector<int>> SplitTour(const Vec3& start, std::span<const Vec3> stops, int parts, const TourCost& cost) {
  SI_CHECK(parts >= 1, "at least one piece");
  const std::vector<Vec3> points(stops.begin(), stops.end());
  std::vector<int> order = peers::TwoOpt(start, points, peers::GreedyTour(start, points));
  // The cost of each stop within the tour: the flight from the previous stop (none for the first) and
  // its dwell. Cut where the running cost passes k * total / parts.
  std::vector<double> step(order.size(), 0.0);
  for (std::size_t k = 0; k < order.size(); ++k) {
    const double flight = k == 0 ? 0.0 : (points[static_cast<std::size_t>(order[k])] -
                                          points[static_cast<std::size_t>(order[k - 1])]).norm();
    step[k] = flight / cost.speed_mps + cost.dwell_s;
  }
  const double total = std::accumulate(step.begin(), step.end(), 0.0);
  std::vector<std::vector<int>> pieces(static_cast<std::size_t>(parts));
  double running = 0.0;
  std::size_t piece = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    running += step[k];
    pieces[piece].push_back(order[k]);
    const double cut = total * static_cast<double>(piece + 1) / parts;
    if (running >= cut && piece + 1 < pieces.size()) ++piece;
  }
  return pieces;
}

std::vector<int> AssignPieces(std::span<const Vec3> member_starts, std::span<const Vec3> stops,
                              const std::vector<std::vector<int>>& pieces, const TourCost& cost) {
  SI_CHECK(member_starts.size() == pieces.size(), "one piece per member");
  SI_CHECK(pieces.size() <= 7, "at most 7 members");
  std::vector<int> perm(pieces.size());
  std::iota(perm.begin(), perm.end(), 0);
  std::vector<int> best = perm;
  double best_cost = std::numeric_limits<double>::infinity();
  do {
    double worst = 0.0;
    for (std::size_t m = 0; m < perm.size(); ++m) {
      const std::vector<int>& p = pieces[static_cast<std::size_t>(perm[m])];
      worst = std::max(worst, PathCost(member_starts[m], stops, p, cost));
    }
    if (worst < best_cost) {
      best_cost = worst;
      best = perm;
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

}  // namespace si::coverage
