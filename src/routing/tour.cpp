#include "routing/tour.h"

#include <algorithm>
#include <limits>

namespace si::routing {

double TourLength(const Vec3& start, const std::vector<Vec3>& points, const std::vector<int>& order) {
  double length = 0.0;
  Vec3 at = start;
  for (const int i : order) {
    const Vec3& p = points[static_cast<std::size_t>(i)];
    length += (p - at).norm();
    at = p;
  }
  return length;
}

std::vector<int> GreedyTour(const Vec3& start, const std::vector<Vec3>& points) {
  std::vector<int> order;
  std::vector<char> used(points.size(), 0);
  Vec3 at = start;
  for (std::size_t k = 0; k < points.size(); ++k) {
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (used[i] != 0) continue;
      const double d = (points[i] - at).norm();
      if (d < best_d) {
        best_d = d;
        best = static_cast<int>(i);
      }
    }
    used[static_cast<std::size_t>(best)] = 1;
    order.push_back(best);
    at = points[static_cast<std::size_t>(best)];
  }
  return order;
}

std::vector<int> TwoOpt(const Vec3& start, const std::vector<Vec3>& points, std::vector<int> order, int max_passes) {
  const std::size_t n = order.size();
  if (n < 2) return order;
  auto at = [&](std::ptrdiff_t k) -> const Vec3& {
    return k < 0 ? start : points[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])];
  };
  for (int pass = 0; pass < max_passes; ++pass) {
    bool improved = false;
    // Reverse order[i..j]: edges (i-1, i) and (j, j+1) become (i-1, j) and (i, j+1); the last edge
    // may be missing (open path).
    for (std::size_t i = 0; i + 1 < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        const auto pi = static_cast<std::ptrdiff_t>(i);
        const auto pj = static_cast<std::ptrdiff_t>(j);
        double before = (at(pi) - at(pi - 1)).norm();
        double after = (at(pj) - at(pi - 1)).norm();
        if (j + 1 < n) {
          before += (at(pj + 1) - at(pj)).norm();
          after += (at(pj + 1) - at(pi)).norm();
        }
        if (after < before - 1e-9) {
          std::reverse(order.begin() + pi, order.begin() + pj + 1);
          improved = true;
        }
      }
    }
    if (!improved) break;
  }
  return order;
}

}  // namespace si::routing
