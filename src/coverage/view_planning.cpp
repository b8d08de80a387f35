#include "coverage/view_planning.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <queue>
#include <tuple>

namespace si::coverage {

std::vector<SurfaceVoxel> ExtractSurface(const CoverageMap& map, std::span<const OrientedBox> boxes) {
  const map::VoxelMap& m = map.voxels();
  std::vector<SurfaceVoxel> out;
  const double half = 0.5 * m.voxel_size_m();
  for (const VoxelIndex& v : m.OccupiedVoxels()) {
    if (v.z < 1) continue;  // the ground layer
    const Vec3 c = m.CenterOf(v);
    bool inside = false;
    for (const OrientedBox& box : boxes) inside = inside || box.Contains(c, half);
    if (!inside) continue;
    Vec3 n = Vec3::Zero();
    for (const VoxelIndex& d : map::FaceNeighbours()) {
      const VoxelIndex u = v + d;
      if (m.Contains(u) && !m.IsOccupied(u) && m.IsSeen(u)) n += Vec3(d.x, d.y, d.z);
    }
    if (n.squaredNorm() < 1e-9) continue;
    out.push_back({v, c, n.normalized()});
  }
  return out;
}

ViewFrame MakeViewFrame(const Vec3& look, double max_pitch_rad) {
  Vec3 f = look.normalized();
  const double horizontal = std::hypot(f.x(), f.y());
  const double pitch = std::atan2(-f.z(), horizontal);  // positive looks down
  double heading = std::atan2(f.y(), f.x());
  if (horizontal < 1e-9) heading = 0.0;
  const double clamped = std::clamp(pitch, -max_pitch_rad, max_pitch_rad);
  f = Vec3(std::cos(clamped) * std::cos(heading), std::cos(clamped) * std::sin(heading), -std::sin(clamped));
  ViewFrame frame;
  frame.forward = f;
  frame.left = Vec3(-std::sin(heading), std::cos(heading), 0.0);
  frame.up = f.cross(frame.left).normalized();  // forward x left: the image's up
  return frame;
}

bool InView(const Vec3& camera_m, const ViewFrame& f, const SurfaceVoxel& s, const ViewParams& p) {
  const Vec3 rel = s.center_m - camera_m;
  const double distance = rel.norm();
  if (distance < p.min_depth_m || distance > p.max_depth_m) return false;
  const double x = rel.dot(f.forward);
  if (x <= 0.0) return false;
  if (std::atan2(std::abs(rel.dot(f.left)), x) > p.half_hfov_rad) return false;
  if (std::atan2(std::abs(rel.dot(f.up)), x) > p.half_vfov_rad) return false;
  return -rel.dot(s.normal) / distance >= std::cos(p.max_incidence_rad);
}

namespace {

using Key = std::tuple<int, int, int>;

// Surface voxels bucketed in cubes of the maximum depth, for the coverage queries.
class SurfaceIndex {
 public:
  SurfaceIndex(std::span<const SurfaceVoxel> surface, double cell_m) : surface_(surface), cell_m_(cell_m) {
    for (std::size_t i = 0; i < surface.size(); ++i) buckets_[KeyOf(surface[i].center_m)].push_back(static_cast<int>(i));
  }

  [[nodiscard]] Key KeyOf(const Vec3& x) const {
    return Key{static_cast<int>(std::floor(x.x() / cell_m_)), static_cast<int>(std::floor(x.y() / cell_m_)),
               static_cast<int>(std::floor(x.z() / cell_m_))};
  }

  // The surface indices a camera at `position` aimed at `target` sees (field of view, depth, incidence,
  // line of sight on the map to the voxel's outer face), ascending.
  [[nodiscard]] std::vector<int> Seen(const CoverageMap& map, const Vec3& position, const Vec3& target,
                                      const ViewParams& p) const {
    std::vector<int> seen;
    const ViewFrame frame = MakeViewFrame(target - position, p.max_pitch_rad);
    const double half_voxel = 0.5 * map.voxels().voxel_size_m();
    const Key c = KeyOf(position);
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = buckets_.find(Key{std::get<0>(c) + dx, std::get<1>(c) + dy, std::get<2>(c) + dz});
          if (it == buckets_.end()) continue;
          for (const int j : it->second) {
            const SurfaceVoxel& t = surface_[static_cast<std::size_t>(j)];
            if (!InView(position, frame, t, p)) continue;
            if (!map.SegmentClearOfOccupied(position, t.center_m + t.normal * half_voxel)) continue;
            seen.push_back(j);
          }
        }
      }
    }
    std::sort(seen.begin(), seen.end());
    return seen;
  }

 private:
  std::span<const SurfaceVoxel> surface_;
  double cell_m_;
  std::map<Key, std::vector<int>> buckets_;
};

// The directions a view of a surface with `normal` may come from: the normal first, then tilted off it
// about the vertical (or, for a floor or a roof, about x) and about the horizontal axis across it.
std::vector<Vec3> ViewDirections(const Vec3& normal, const ViewParams& p) {
  std::vector<Vec3> dirs{normal};
  const Vec3 across = std::abs(normal.z()) > 0.9 ? Vec3::UnitX() : Vec3::UnitZ();
  const Vec3 side = normal.cross(across).normalized();
  for (const double tilt : p.tilt_rad) {
    for (const Vec3& axis : {across, side}) {
      for (const double sign : {1.0, -1.0}) {
        dirs.push_back(Eigen::AngleAxisd(sign * tilt, axis) * normal);
      }
    }
  }
  return dirs;
}

// The first of the stand-offs (the full one, then nearer) along `dir` from `target` that is flyable and
// in line of sight of it.
std::optional<Vec3> FlyableStandoff(const CoverageMap& map, const Vec3& target, const Vec3& dir, double standoff_m) {
  for (const double share : {1.0, 0.8, 0.6}) {
    const Vec3 position = target + dir * (standoff_m * share);
    if (map.Flyable(map.voxels().IndexOf(position)) && map.SegmentClearOfOccupied(position, target)) return position;
  }
  return {};
}

}  // namespace

std::vector<View> CandidateViews(const CoverageMap& map, std::span<const SurfaceVoxel> surface, const ViewParams& p) {
  const map::VoxelMap& m = map.voxels();
  const SurfaceIndex index(surface, p.max_depth_m);
  std::vector<View> out;
  std::map<Key, bool> used_cells;
  const int s = p.candidate_stride_voxels;
  const auto div = [](int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); };
  for (const SurfaceVoxel& sv : surface) {
    const Key cell{div(sv.voxel.x, s), div(sv.voxel.y, s), div(sv.voxel.z, s)};
    if (used_cells.count(cell) != 0) continue;
    used_cells[cell] = true;
    // Aim at the voxel's outer face, so that its own neighbours do not block the line of sight.
    const Vec3 target = sv.center_m + sv.normal * (0.5 * m.voxel_size_m());
    for (const Vec3& dir : ViewDirections(sv.normal, p)) {
      const std::optional<Vec3> position = FlyableStandoff(map, target, dir, p.standoff_m);
      if (!position) continue;
      View view;
      view.position_m = *position;
      view.target_m = target;
      view.covers = index.Seen(map, *position, target, p);
      if (!view.covers.empty()) {
        out.push_back(std::move(view));
        break;
      }
    }
  }
  return out;
}

std::vector<char> SeenByAny(const CoverageMap& map, std::span<const SurfaceVoxel> surface,
                            std::span<const std::pair<Vec3, Vec3>> views, const ViewParams& p) {
  std::vector<char> seen(surface.size(), 0);
  if (surface.empty()) return seen;
  const SurfaceIndex index(surface, p.max_depth_m);
  for (const auto& [position, target] : views) {
    for (const int j : index.Seen(map, position, target, p)) seen[static_cast<std::size_t>(j)] = 1;
  }
  return seen;
}

std::vector<int> GreedyCover(std::span<const View> candidates, int surface_count, int min_new_coverage) {
  std::vector<char> covered(static_cast<std::size_t>(std::max(surface_count, 0)), 0);
  // Lazy greedy: a candidate's gain only falls as others are chosen, so a stale heap entry is an upper
  // bound; re-evaluate the top until it is current.
  using Entry = std::pair<int, int>;  // (gain, -index): larger gain first, then the lower index
  std::priority_queue<Entry> heap;
  for (std::size_t i = 0; i < candidates.size(); ++i)
    heap.push({static_cast<int>(candidates[i].covers.size()), -static_cast<int>(i)});
  std::vector<int> chosen;
  while (!heap.empty()) {
    const auto [stale_gain, neg_index] = heap.top();
    heap.pop();
    const View& view = candidates[static_cast<std::size_t>(-neg_index)];
    int gain = 0;
    for (const int j : view.covers) gain += covered[static_cast<std::size_t>(j)] == 0 ? 1 : 0;
    if (gain < min_new_coverage) continue;
    if (gain != stale_gain) {  // stale: back in with its current gain
      heap.push({gain, neg_index});
      continue;
    }
    chosen.push_back(-neg_index);
    for (const int j : view.covers) covered[static_cast<std::size_t>(j)] = 1;
  }
  return chosen;
}

}  // namespace si::coverage
