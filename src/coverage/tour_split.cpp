#include "coverage/tour_split.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "core/check.h"
#include "routing/tour.h"

namespace si::coverage {

namespace {

double OpenLength(const Vec3& start, const std::vector<Vec3>& points, const std::vector<int>& order) {
  return routing::TourLength(start, points, order);
}

// Or-opt: moves single stops to the position that shortens the open tour most, while one does.
std::vector<int> OrOpt(const Vec3& start, const std::vector<Vec3>& points, std::vector<int> order, int max_passes) {
  for (int pass = 0; pass < max_passes; ++pass) {
    bool improved = false;
    for (std::size_t i = 0; i < order.size(); ++i) {
      const double before = OpenLength(start, points, order);
      std::vector<int> rest = order;
      const int moved = rest[i];
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(i));
      double best = before - 1e-9;
      std::size_t best_at = order.size();
      for (std::size_t at = 0; at <= rest.size(); ++at) {
        if (at == i) continue;
        std::vector<int> candidate = rest;
        candidate.insert(candidate.begin() + static_cast<std::ptrdiff_t>(at), moved);
        const double length = OpenLength(start, points, candidate);
        if (length < best) {
          best = length;
          best_at = at;
        }
      }
      if (best_at != order.size()) {
        rest.insert(rest.begin() + static_cast<std::ptrdiff_t>(best_at), moved);
        order = std::move(rest);
        improved = true;
      }
    }
    if (!improved) break;
  }
  return order;
}

}  // namespace

std::vector<int> ImproveTour(const Vec3& start, std::span<const Vec3> stops, std::vector<int> order) {
  const std::vector<Vec3> points(stops.begin(), stops.end());
  // Or-opt costs O(n^3) a pass: only on tours small enough for it.
  for (int round = 0; round < 8; ++round) {
    const double before = OpenLength(start, points, order);
    order = routing::TwoOpt(start, points, std::move(order));
    if (points.size() <= 150) order = OrOpt(start, points, std::move(order), 4);
    if (OpenLength(start, points, order) >= before - 1e-9) break;
  }
  return order;
}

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
  std::vector<int> order = ImproveTour(start, stops, routing::GreedyTour(start, points));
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
    // A stop whose middle lies past the current piece's end starts the next piece.
    const double cut = total * static_cast<double>(piece + 1) / parts;
    if (piece + 1 < pieces.size() && !pieces[piece].empty() && running + 0.5 * step[k] > cut) ++piece;
    pieces[piece].push_back(order[k]);
    running += step[k];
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
