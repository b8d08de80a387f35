#include "cyclops/escape_map.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace si::cyclops {
namespace {

constexpr std::array<std::array<int, 3>, 6> kSteps = {
    {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}}};

}  // namespace

EscapeMap::EscapeMap(const Vec3& centre_m, double voxel_m, double half_width_m, double height_m) : voxel_m_(voxel_m) {
  const int half = std::max(1, static_cast<int>(std::ceil(half_width_m / voxel_m)));
  size_ = {2 * half + 1, 2 * half + 1, std::max(2, static_cast<int>(std::ceil(height_m / voxel_m)))};
  origin_m_ = centre_m - Vec3(half + 0.5, half + 0.5, 0.5) * voxel_m;
  state_.assign(static_cast<std::size_t>(Count()), kUnknown);
}

std::optional<int> EscapeMap::VoxelOf(const Vec3& p_m) const {
  if (state_.empty()) return std::nullopt;
  std::array<int, 3> c{};
  for (int a = 0; a < 3; ++a) {
    const double u = std::floor((p_m[a] - origin_m_[a]) / voxel_m_);
    if (!(u >= 0.0 && u < size_[a])) return std::nullopt;
    c[a] = static_cast<int>(u);
  }
  return c[0] + size_[0] * (c[1] + size_[1] * c[2]);
}

Vec3 EscapeMap::Centre(int index) const {
  const int x = index % size_[0];
  const int y = (index / size_[0]) % size_[1];
  const int z = index / (size_[0] * size_[1]);
  return origin_m_ + voxel_m_ * Vec3(x + 0.5, y + 0.5, z + 0.5);
}

void EscapeMap::Mark(int index, std::uint8_t state) {
  if (state == kOccupied || state_[index] == kUnknown) state_[index] = state;
}

bool EscapeMap::Clip(const Vec3& origin_m, const Vec3& unit, double& t0, double& t1) const {
  // The part of the ray inside the box (slabs).
  const Vec3 lo = origin_m_;
  const Vec3 hi = origin_m_ + voxel_m_ * Vec3(size_[0], size_[1], size_[2]);
  for (int a = 0; a < 3 && t0 <= t1; ++a) {
    if (std::abs(unit[a]) < 1e-12) {
      if (origin_m[a] < lo[a] || origin_m[a] > hi[a]) return false;
      continue;
    }
    const double ta = (lo[a] - origin_m[a]) / unit[a];
    const double tb = (hi[a] - origin_m[a]) / unit[a];
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
  }
  return t0 <= t1;
}

void EscapeMap::AddScan(const Vec3& origin_m, const std::vector<Vec3>& points_m, double ground_z_m) {
  if (state_.empty()) return;
  const double step_m = 0.5 * voxel_m_;
  for (const Vec3& p : points_m) {
    const Vec3 d = p - origin_m;
    const double length = d.norm();
    if (!(length > 0.0)) continue;
    double t0 = 0.0;
    double t1 = length;
    const std::optional<int> end = VoxelOf(p);
    if (Clip(origin_m, d / length, t0, t1)) {
      for (double t = t0; t <= t1; t += step_m) {
        const std::optional<int> v = VoxelOf(origin_m + d * (t / length));
        if (v && v != end) Mark(*v, kFree);
      }
    }
    if (end && p.z() > ground_z_m) Mark(*end, kOccupied);
  }
}

void EscapeMap::AddSilentRay(const Vec3& origin_m, const Vec3& unit, double from_m, double to_m) {
  if (state_.empty()) return;
  double t0 = from_m;
  double t1 = to_m;
  if (!Clip(origin_m, unit, t0, t1)) return;
  for (double t = t0; t <= t1; t += 0.5 * voxel_m_) {
    if (const std::optional<int> v = VoxelOf(origin_m + unit * t)) Mark(*v, kFree);
  }
}

void EscapeMap::Merge(const msg::EscapeMap& other) {
  if (state_.empty()) return;
  const int n = other.size[0] * other.size[1] * other.size[2];
  if (static_cast<int>(other.state.size()) != n) return;
  for (int i = 0; i < n; ++i) {
    if (other.state[i] == kUnknown) continue;
    const int x = i % other.size[0];
    const int y = (i / other.size[0]) % other.size[1];
    const int z = i / (other.size[0] * other.size[1]);
    const Vec3 c = other.origin_m + other.voxel_m * Vec3(x + 0.5, y + 0.5, z + 0.5);
    if (const std::optional<int> mine = VoxelOf(c)) Mark(*mine, other.state[i]);
  }
}

msg::EscapeMap EscapeMap::Encode() const { return {origin_m_, size_, voxel_m_, state_}; }

bool EscapeMap::Clear(int index) const {
  if (state_[index] == kOccupied) return false;
  const int x = index % size_[0];
  const int y = (index / size_[0]) % size_[1];
  const int z = index / (size_[0] * size_[1]);
  for (int dz = -1; dz <= 1; ++dz) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx;
        const int ny = y + dy;
        const int nz = z + dz;
        if (nx < 0 || ny < 0 || nz < 0 || nx >= size_[0] || ny >= size_[1] || nz >= size_[2]) continue;
        if (state_[nx + size_[0] * (ny + size_[1] * nz)] == kOccupied) return false;
      }
    }
  }
  return true;
}

std::optional<Vec3> EscapeMap::NextPoint(const Vec3& position_m, const std::function<bool(int)>& passable,
                                         const std::function<bool(int)>& is_exit, int lookahead) const {
  const std::optional<int> start = VoxelOf(position_m);
  if (!start) return std::nullopt;
  std::vector<int> parent(static_cast<std::size_t>(Count()), -1);
  std::deque<int> queue = {*start};
  parent[*start] = *start;
  int exit = -1;
  while (!queue.empty() && exit < 0) {
    const int c = queue.front();
    queue.pop_front();
    if (c != *start && is_exit(c)) {
      exit = c;
      break;
    }
    const int x = c % size_[0];
    const int y = (c / size_[0]) % size_[1];
    const int z = c / (size_[0] * size_[1]);
    for (const auto& s : kSteps) {
      const int nx = x + s[0];
      const int ny = y + s[1];
      const int nz = z + s[2];
      if (nx < 0 || ny < 0 || nz < 0 || nx >= size_[0] || ny >= size_[1] || nz >= size_[2]) continue;
      const int n = nx + size_[0] * (ny + size_[1] * nz);
      if (parent[n] >= 0 || !Clear(n) || !passable(n)) continue;
      parent[n] = c;
      queue.push_back(n);
    }
  }
  if (exit < 0) return std::nullopt;
  std::vector<int> path = {exit};
  while (path.back() != *start) path.push_back(parent[path.back()]);
  std::reverse(path.begin(), path.end());  // start ... exit
  const std::size_t at = std::min(path.size() - 1, static_cast<std::size_t>(std::max(1, lookahead)));
  return Centre(path[at]);
}

}  // namespace si::cyclops
