#include "coverage/mapping_route.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace si::coverage {
namespace {

double Gap(const BoxCluster& a, const BoxCluster& b) {
  const Vec3 gap = (a.min_m - b.max_m).cwiseMax(b.min_m - a.max_m).cwiseMax(Vec3::Zero());
  return gap.norm();
}

}  // namespace

Aabb WorldBounds(const OrientedBox& box) {
  Aabb b;
  for (const Vec3& c : box.Corners()) b.Extend(c);
  return b;
}

std::vector<BoxCluster> ClusterBoxes(std::span<const OrientedBox> boxes, double join_distance_m) {
  std::vector<BoxCluster> clusters;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    BoxCluster c;
    c.boxes = {static_cast<int>(i)};
    const Aabb bounds = WorldBounds(boxes[i]);
    c.min_m = bounds.min_m;
    c.max_m = bounds.max_m;
    const Vec3& s = boxes[i].size_m;
    c.area_m2 = 2.0 * (s.x() * s.y() + s.y() * s.z() + s.x() * s.z());
    clusters.push_back(std::move(c));
  }
  // Merge until no two clusters are within the distance (first pair in index order each time).
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t a = 0; a < clusters.size() && !merged; ++a) {
      for (std::size_t b = a + 1; b < clusters.size() && !merged; ++b) {
        if (Gap(clusters[a], clusters[b]) > join_distance_m) continue;
        BoxCluster& x = clusters[a];
        x.boxes.insert(x.boxes.end(), clusters[b].boxes.begin(), clusters[b].boxes.end());
        std::sort(x.boxes.begin(), x.boxes.end());
        x.min_m = x.min_m.cwiseMin(clusters[b].min_m);
        x.max_m = x.max_m.cwiseMax(clusters[b].max_m);
        x.area_m2 += clusters[b].area_m2;
        clusters.erase(clusters.begin() + static_cast<std::ptrdiff_t>(b));
        merged = true;
      }
    }
  }
  return clusters;
}

std::vector<std::vector<int>> ShareClusters(std::span<const BoxCluster> clusters, std::span<const double> weights) {
  std::vector<std::vector<int>> out(weights.size());
  if (out.empty() || clusters.empty()) return out;
  Vec3 lo = Vec3::Constant(1e18);
  Vec3 hi = Vec3::Constant(-1e18);
  for (const BoxCluster& c : clusters) {
    const Vec3 centre = 0.5 * (c.min_m + c.max_m);
    lo = lo.cwiseMin(centre);
    hi = hi.cwiseMax(centre);
  }
  const int axis = (hi.x() - lo.x()) >= (hi.y() - lo.y()) ? 0 : 1;
  std::vector<int> order(clusters.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return clusters[static_cast<std::size_t>(a)].min_m[axis] + clusters[static_cast<std::size_t>(a)].max_m[axis] <
           clusters[static_cast<std::size_t>(b)].min_m[axis] + clusters[static_cast<std::size_t>(b)].max_m[axis];
  });
  double total = 0.0;
  for (const BoxCluster& c : clusters) total += c.area_m2;
  double weight_sum = 0.0;
  for (const double w : weights) weight_sum += w;
  double running = 0.0;
  std::size_t e = 0;
  double share_end = total * weights[0] / weight_sum;  // where explorer e's run ends
  for (std::size_t k = 0; k < order.size(); ++k) {
    const BoxCluster& c = clusters[static_cast<std::size_t>(order[k])];
    // Move to the next explorer when this cluster's middle lies past the current run's end.
    const double middle = running + 0.5 * c.area_m2;
    while (e + 1 < out.size() && middle > share_end && !out[e].empty()) {
      ++e;
      share_end += total * weights[e] / weight_sum;
    }
    out[e].push_back(order[k]);
    running += c.area_m2;
  }
  return out;
}

std::vector<std::vector<BoxCluster>> ShareBoxes(std::span<const OrientedBox> boxes, std::span<const double> weights,
                                                double join_distance_m) {
  const std::vector<BoxCluster> singles = ClusterBoxes(boxes, -1.0);  // no gap is below -1: one box each
  const std::vector<std::vector<int>> shares = ShareClusters(singles, weights);
  std::vector<std::vector<BoxCluster>> out;
  for (const std::vector<int>& share : shares) {
    std::vector<OrientedBox> mine;
    std::vector<int> ids;
    for (const int k : share) {
      const int box = singles[static_cast<std::size_t>(k)].boxes.front();
      mine.push_back(boxes[static_cast<std::size_t>(box)]);
      ids.push_back(box);
    }
    std::vector<BoxCluster> clusters = ClusterBoxes(mine, join_distance_m);
    for (BoxCluster& c : clusters) {
      for (int& b : c.boxes) b = ids[static_cast<std::size_t>(b)];  // back to the scenario's box indices
      std::sort(c.boxes.begin(), c.boxes.end());
    }
    out.push_back(std::move(clusters));
  }
  return out;
}

std::vector<Vec3> OrbitRoute(const BoxCluster& cluster, double distance_m, double layer_spacing_m,
                             double min_altitude_m, const Vec3& from) {
  const double x0 = cluster.min_m.x() - distance_m;
  const double x1 = cluster.max_m.x() + distance_m;
  const double y0 = cluster.min_m.y() - distance_m;
  const double y1 = cluster.max_m.y() + distance_m;
  const double xm = 0.5 * (x0 + x1);
  const double ym = 0.5 * (y0 + y1);
  // Counter-clockwise: corners and midpoints.
  const std::vector<std::pair<double, double>> ring = {{x0, y0}, {xm, y0}, {x1, y0}, {x1, ym},
                                                       {x1, y1}, {xm, y1}, {x0, y1}, {x0, ym}};
  std::size_t first = 0;
  double best = 1e18;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const double d = std::hypot(ring[k].first - from.x(), ring[k].second - from.y());
    if (d < best) {
      best = d;
      first = k;
    }
  }
  std::vector<double> layers;
  const double bottom = std::max(min_altitude_m, cluster.min_m.z() + 0.5 * layer_spacing_m);
  const double top = std::max(min_altitude_m, cluster.max_m.z() + 0.5 * distance_m);
  for (double z = bottom; z < top - 0.5 * layer_spacing_m; z += layer_spacing_m) layers.push_back(z);
  layers.push_back(top);
  std::vector<Vec3> route;
  for (const double z : layers) {
    for (std::size_t k = 0; k <= ring.size(); ++k) {  // back to the first point: a closed loop
      const auto& [x, y] = ring[(first + k) % ring.size()];
      route.emplace_back(x, y, z);
    }
  }
  return route;
}

}  // namespace si::coverage
