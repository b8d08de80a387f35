#include "cyclops/lattice.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace si::cyclops {

bool LatticeDef::Contains(const CellCoord& c) const {
  for (int a = 0; a < 3; ++a) {
    if (c[a] < 0 || c[a] >= size[a]) return false;
  }
  return true;
}

CellCoord LatticeDef::Coord(int index) const {
  const int x = index % size[0];
  const int y = (index / size[0]) % size[1];
  const int z = index / (size[0] * size[1]);
  return {x, y, z};
}

Vec3 LatticeDef::Centre(int index) const {
  const CellCoord c = Coord(index);
  return origin_m + grid_m * Vec3(c[0] + 0.5, c[1] + 0.5, c[2] + 0.5);
}

std::optional<int> LatticeDef::CellOf(const Vec3& p_m) const {
  CellCoord c{};
  for (int a = 0; a < 3; ++a) {
    const double u = std::floor((p_m[a] - origin_m[a]) / grid_m);
    if (!(u >= 0.0 && u < size[a])) return std::nullopt;
    c[a] = static_cast<int>(u);
  }
  return Index(c);
}

int LatticeDef::NearestCell(const Vec3& p_m) const {
  CellCoord c{};
  for (int a = 0; a < 3; ++a) {
    const double u = std::floor((p_m[a] - origin_m[a]) / grid_m);
    c[a] = static_cast<int>(std::clamp(std::isfinite(u) ? u : 0.0, 0.0, static_cast<double>(size[a] - 1)));
  }
  return Index(c);
}

LatticeDef MakeLattice(const std::vector<OrientedBox>& boxes, const std::vector<Vec3>& points, double grid_m,
                       double margin_m, double floor_z_m) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  auto grow = [&](const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& box : boxes) {
    for (const Vec3& c : box.Corners()) grow(c);
  }
  for (const Vec3& p : points) grow(p);
  LatticeDef def;
  def.grid_m = grid_m;
  if (!std::isfinite(lo.x())) return def;  // nothing to cover
  lo -= Vec3::Constant(margin_m);
  hi += Vec3::Constant(margin_m);
  lo.z() = floor_z_m;
  hi.z() = std::max(hi.z(), floor_z_m + grid_m);
  def.origin_m = lo;
  for (int a = 0; a < 3; ++a) def.size[a] = std::max(1, static_cast<int>(std::ceil((hi[a] - lo[a]) / grid_m)));
  return def;
}

const std::array<CellCoord, 6>& FaceDirections() {
  static const std::array<CellCoord, 6> dirs = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {-1, 0, 0}}};
  return dirs;
}

namespace {

CellCoord Add(const CellCoord& a, const CellCoord& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }

}  // namespace

std::vector<Viewpoint> SurfaceViewpoints(const LatticeDef& lattice, const std::vector<std::uint8_t>& blocked,
                                         const std::vector<OrientedBox>& boxes) {
  std::vector<int> surface;
  for (int i = 0; i < lattice.Count(); ++i) {
    if (blocked[i] == 0) continue;
    const Vec3 c = lattice.Centre(i);
    if (std::any_of(boxes.begin(), boxes.end(), [&](const OrientedBox& b) { return b.Contains(c); })) {
      surface.push_back(i);
    }
  }
  // Direction first, so that a viewpoint several surface cells share keeps the highest-priority normal.
  std::vector<int> normal_of(static_cast<std::size_t>(lattice.Count()), -1);
  const auto& dirs = FaceDirections();
  for (int d = 0; d < 6; ++d) {
    for (const int s : surface) {
      const CellCoord n = Add(lattice.Coord(s), dirs[d]);
      if (!lattice.Contains(n)) continue;
      const int v = lattice.Index(n);
      if (blocked[v] == 0 && normal_of[v] < 0) normal_of[v] = d;
    }
  }
  std::vector<Viewpoint> out;
  for (int i = 0; i < lattice.Count(); ++i) {
    if (normal_of[i] < 0) continue;
    const CellCoord& d = dirs[normal_of[i]];
    out.push_back({i, lattice.Centre(i), Vec3(d[0], d[1], d[2])});
  }
  return out;
}

std::vector<std::uint8_t> Overlay(const LatticeDef& lattice, const std::vector<std::uint8_t>& blocked,
                                  const std::vector<Vec3>& others_m, bool dead_ends) {
  std::vector<std::uint8_t> out = blocked;
  const auto& dirs = FaceDirections();
  for (const Vec3& p : others_m) {
    const int c = lattice.NearestCell(p);
    out[c] = 1;
    for (const auto& d : dirs) {
      const CellCoord n = Add(lattice.Coord(c), d);
      if (lattice.Contains(n)) out[lattice.Index(n)] = 1;
    }
  }
  if (!dead_ends) return out;
  const std::vector<std::uint8_t> before = out;
  for (int i = 0; i < lattice.Count(); ++i) {
    if (before[i] != 0) continue;
    int open = 0;
    for (const auto& d : dirs) {
      const CellCoord n = Add(lattice.Coord(i), d);
      open += lattice.Contains(n) && before[lattice.Index(n)] == 0;
    }
    if (open <= 2) out[i] = 1;
  }
  return out;
}

std::vector<std::vector<std::size_t>> RoundRobinSplit(const std::vector<Viewpoint>& viewpoints,
                                                      const std::vector<Vec3>& starts_m) {
  std::vector<std::vector<std::size_t>> lists(starts_m.size());
  if (starts_m.empty()) return lists;
  std::vector<bool> taken(viewpoints.size(), false);
  std::vector<Vec3> last = starts_m;
  std::size_t left = viewpoints.size();
  while (left > 0) {
    for (std::size_t d = 0; d < starts_m.size() && left > 0; ++d) {
      std::size_t best = viewpoints.size();
      double best_d2 = std::numeric_limits<double>::infinity();
      for (std::size_t v = 0; v < viewpoints.size(); ++v) {
        if (taken[v]) continue;
        const double d2 = (viewpoints[v].position_m - last[d]).squaredNorm();
        if (d2 < best_d2) {
          best_d2 = d2;
          best = v;
        }
      }
      taken[best] = true;
      --left;
      lists[d].push_back(best);
      last[d] = viewpoints[best].position_m;
    }
  }
  return lists;
}

std::optional<int> NextCell(const LatticeDef& lattice, const std::vector<std::uint8_t>& blocked, int start, int goal) {
  if (start == goal) return start;
  if (blocked[goal] != 0) return std::nullopt;
  // From the goal outward: the first neighbour of `start` reached, in direction order, is the next cell.
  std::vector<int> dist(static_cast<std::size_t>(lattice.Count()), -1);
  std::deque<int> queue = {goal};
  dist[goal] = 0;
  const auto& dirs = FaceDirections();
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    for (const auto& d : dirs) {
      const CellCoord n = Add(lattice.Coord(c), d);
      if (!lattice.Contains(n)) continue;
      const int ni = lattice.Index(n);
      if (dist[ni] >= 0) continue;
      if (ni == start) {
        dist[ni] = dist[c] + 1;
        // Every neighbour of start at distance dist[c] is a shortest next cell; take the lowest index.
        int best = c;
        for (const auto& d2 : dirs) {
          const CellCoord m = Add(lattice.Coord(start), d2);
          if (!lattice.Contains(m)) continue;
          const int mi = lattice.Index(m);
          if (dist[mi] == dist[c] && mi < best) best = mi;
        }
        return best;
      }
      if (blocked[ni] != 0) continue;
      dist[ni] = dist[c] + 1;
      queue.push_back(ni);
    }
  }
  return std::nullopt;
}

std::optional<int> PathSteps(const LatticeDef& lattice, const std::vector<std::uint8_t>& blocked, int start, int goal) {
  if (start == goal) return 0;
  std::vector<int> dist(static_cast<std::size_t>(lattice.Count()), -1);
  std::deque<int> queue = {start};
  dist[start] = 0;
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    for (const auto& d : FaceDirections()) {
      const CellCoord n = Add(lattice.Coord(c), d);
      if (!lattice.Contains(n)) continue;
      const int ni = lattice.Index(n);
      if (dist[ni] >= 0 || (blocked[ni] != 0 && ni != goal)) continue;
      dist[ni] = dist[c] + 1;
      if (ni == goal) return dist[ni];
      queue.push_back(ni);
    }
  }
  return std::nullopt;
}

int NearestReachableCell(const LatticeDef& lattice, const std::vector<std::uint8_t>& blocked, int start, int goal) {
  const Vec3 target = lattice.Centre(goal);
  int best = start;
  double best_d2 = (lattice.Centre(start) - target).squaredNorm();
  std::vector<std::uint8_t> reached(static_cast<std::size_t>(lattice.Count()), 0);
  std::deque<int> queue = {start};
  reached[start] = 1;
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    const double d2 = (lattice.Centre(c) - target).squaredNorm();
    if (d2 < best_d2 || (d2 == best_d2 && c < best)) {
      best = c;
      best_d2 = d2;
    }
    for (const auto& d : FaceDirections()) {
      const CellCoord n = Add(lattice.Coord(c), d);
      if (!lattice.Contains(n)) continue;
      const int ni = lattice.Index(n);
      if (reached[ni] != 0 || blocked[ni] != 0) continue;
      reached[ni] = 1;
      queue.push_back(ni);
    }
  }
  return best;
}

}  // namespace si::cyclops
