#include "coverage/coverage_map.h"

#include <algorithm>
#include <cmath>

#include "coverage/mapping_route.h"

namespace si::coverage {

map::VoxelMapConfig CoverageVoxelConfig(const CoverageConfig& config, std::span<const OrientedBox> boxes) {
  Aabb all;
  for (const OrientedBox& box : boxes) {
    const Aabb b = WorldBounds(box);
    all.Extend(b.min_m);
    all.Extend(b.max_m);
  }
  const Vec3 lo = boxes.empty() ? Vec3::Zero() : all.min_m;
  const Vec3 hi = boxes.empty() ? Vec3::Zero() : all.max_m;
  map::VoxelMapConfig m;
  m.voxel_size_m = config.voxel_size_m;
  // The origin on whole voxels of the world, so that maps over the same boxes agree exactly.
  const double s = config.voxel_size_m;
  m.global_min_W_m = Vec3(std::floor((lo.x() - config.map_margin_m) / s) * s,
                          std::floor((lo.y() - config.map_margin_m) / s) * s, 0.0);
  m.global_max_W_m = Vec3(std::ceil((hi.x() + config.map_margin_m) / s) * s,
                          std::ceil((hi.y() + config.map_margin_m) / s) * s,
                          std::ceil((std::max(hi.z(), 0.0) + config.map_top_margin_m) / s) * s);
  m.ground_clearance_m = 0.0;  // the ground is below the minimum altitude anyway
  m.drone_filter_half_size_m = 1.0;
  m.drone_filter_shape = map::DroneFilterShape::kSphere;
  return m;
}

CoverageMap::CoverageMap(const CoverageConfig& config, std::span<const OrientedBox> boxes)
    : config_(config), maps_(CoverageVoxelConfig(config, boxes)) {
  const map::VoxelMap& m = voxels();
  roi_.assign(m.VoxelCount(), 0);
  near_.assign(m.VoxelCount(), 0);
  min_z_index_ = static_cast<int>(std::ceil(config.min_altitude_m / config.voxel_size_m - 0.5));
  floor_z_index_ = static_cast<int>(std::ceil(config.far_unseen_floor_m / config.voxel_size_m - 0.5));
  const VoxelIndex d = m.dims();
  for (const OrientedBox& box : boxes) {
    const Aabb bounds = WorldBounds(box);
    const VoxelIndex a = m.IndexOf(bounds.min_m - Vec3::Constant(config.box_margin_m + config.voxel_size_m));
    const VoxelIndex b = m.IndexOf(bounds.max_m + Vec3::Constant(config.box_margin_m + config.voxel_size_m));
    for (int z = std::max(0, a.z); z <= std::min(d.z - 1, b.z); ++z) {
      for (int y = std::max(0, a.y); y <= std::min(d.y - 1, b.y); ++y) {
        for (int x = std::max(0, a.x); x <= std::min(d.x - 1, b.x); ++x) {
          if (box.Contains(m.CenterOf({x, y, z}), config.box_margin_m)) roi_[Linear({x, y, z})] = 1;
        }
      }
    }
  }
  CountUnseenAround();
}

void CoverageMap::CountUnseenAround() {
  const int r = config_.unknown_clearance_voxels;
  const VoxelIndex d = voxels().dims();
  unseen_near_.assign(voxels().VoxelCount(), 0);
  if (r <= 0) return;
  for (int z = 0; z < d.z; ++z) {
    for (int y = 0; y < d.y; ++y) {
      for (int x = 0; x < d.x; ++x) {
        const VoxelIndex v{x, y, z};
        if (roi_[Linear(v)] == 0 || voxels().IsSeen(v)) continue;
        ForEachAround(v, r, [&](std::size_t w) {
          if (roi_[w] != 0) ++unseen_near_[w];
        });
      }
    }
  }
}

void CoverageMap::NewlySeen(const VoxelIndex& v) {
  if (config_.unknown_clearance_voxels <= 0 || roi_[Linear(v)] == 0) return;
  ForEachAround(v, config_.unknown_clearance_voxels, [&](std::size_t w) {
    if (roi_[w] != 0 && unseen_near_[w] > 0) --unseen_near_[w];
  });
}

void CoverageMap::Occupied(const VoxelIndex& v) {
  // The ground layer keeps no clearance of its own: the minimum altitude keeps vehicles off it (with it,
  // the lowest flyable layer would be clearance_voxels above the ground, and a deck 5 m up would leave
  // no flyable layer under it, where spawns may stand).
  if (v.z == 0 && min_z_index_ > 0) return;
  ForEachAround(v, config_.clearance_voxels, [&](std::size_t w) { near_[w] = 1; });
}

void CoverageMap::InsertScan(std::span<const Vec3> points_W, const Vec3& origin_W, const Vec3& own_W,
                             std::span<const Vec3> others_W, std::vector<map::MapVoxel>* events) {
  std::vector<map::MapVoxel> fresh;
  maps_.InsertScan(points_W, own_W, others_W, &fresh);
  for (const map::MapVoxel& e : fresh) Occupied(e.voxel);
  std::vector<Vec3> carved;
  carved.reserve(points_W.size() / static_cast<std::size_t>(config_.carve_ray_stride) + 1);
  for (std::size_t i = 0; i < points_W.size(); i += static_cast<std::size_t>(config_.carve_ray_stride))
    carved.push_back(points_W[i]);
  const std::size_t occupied_count = fresh.size();
  maps_.CarveScan(carved, origin_W, map::kGlobalMapId, &fresh);
  for (std::size_t i = occupied_count; i < fresh.size(); ++i) {
    if (fresh[i].map_id == map::kGlobalMapId) NewlySeen(fresh[i].voxel);
  }
  if (events == nullptr) return;
  events->insert(events->end(), fresh.begin(), fresh.begin() + static_cast<std::ptrdiff_t>(occupied_count));
  // Seen-free space matters to the others near the boxes, and elsewhere where they may descend.
  for (std::size_t i = occupied_count; i < fresh.size(); ++i) {
    if (NearBox(fresh[i].voxel) || config_.far_descent_seen_only) events->push_back(fresh[i]);
  }
}

bool CoverageMap::Apply(const map::MapUpdate& update) {
  // The voxels this update shows free that this map had not seen (they change what is near the unseen).
  std::vector<VoxelIndex> unseen;
  for (const map::MapUpdateSection& s : update.sections) {
    if (s.map_id != map::kGlobalMapId || s.event != map::VoxelEvent::kSeenFree) continue;
    for (const VoxelIndex& v : s.voxels) {
      if (voxels().Contains(v) && !voxels().IsSeen(v)) unseen.push_back(v);
    }
  }
  const bool whole = update.Apply(maps_);
  std::sort(unseen.begin(), unseen.end());
  unseen.erase(std::unique(unseen.begin(), unseen.end()), unseen.end());
  for (const VoxelIndex& v : unseen) {
    if (voxels().IsSeen(v)) NewlySeen(v);
  }
  for (const map::MapUpdateSection& s : update.sections) {
    if (s.map_id != map::kGlobalMapId || s.event != map::VoxelEvent::kOccupied) continue;
    for (const VoxelIndex& v : s.voxels) Occupied(v);
  }
  return whole;
}

void CoverageMap::MarkSeen(const Vec3& p_W) {
  const VoxelIndex v = voxels().IndexOf(p_W);
  if (voxels().Contains(v) && maps_.global().MarkSeen(v)) NewlySeen(v);
}

bool CoverageMap::Flyable(const VoxelIndex& v, bool relaxed) const {
  const map::VoxelMap& m = voxels();
  if (!m.Contains(v) || v.z < min_z_index_) return false;
  const std::size_t i = Linear(v);
  if (near_[i] != 0 || m.IsOccupied(v)) return false;
  if (roi_[i] == 0) return !seen_only_ || relaxed || m.IsSeen(v);
  return m.IsSeen(v) && unseen_near_[i] == 0;
}

bool CoverageMap::StepFlyable(const VoxelIndex& from, const VoxelIndex& to) const {
  if (to.z > from.z || !config_.far_descent_seen_only || roi_[Linear(to)] != 0) return true;
  if (to.z == from.z && to.z >= floor_z_index_) return true;
  const map::VoxelMap& m = voxels();
  if (m.IsSeen(to)) return true;
  for (const VoxelIndex& d : {VoxelIndex{1, 0, 0}, VoxelIndex{-1, 0, 0}, VoxelIndex{0, 1, 0}, VoxelIndex{0, -1, 0}}) {
    if (m.Contains(to + d) && m.IsSeen(to + d) && !m.IsOccupied(to + d)) return true;
  }
  return false;
}

bool CoverageMap::ClearOfOccupied(const VoxelIndex& v) const {
  const map::VoxelMap& m = voxels();
  return m.Contains(v) && v.z >= min_z_index_ && near_[Linear(v)] == 0 && !m.IsOccupied(v);
}

bool CoverageMap::SegmentFlyable(const Vec3& a_W, const Vec3& b_W, bool any_descent) const {
  const double length = (b_W - a_W).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.25 * config_.voxel_size_m))));
  VoxelIndex previous = voxels().IndexOf(a_W);
  for (int k = 0; k <= steps; ++k) {
    const VoxelIndex v = voxels().IndexOf(a_W + (b_W - a_W) * (static_cast<double>(k) / steps));
    if (!Flyable(v, any_descent) || (!any_descent && !StepFlyable(previous, v))) return false;
    previous = v;
  }
  return true;
}

bool CoverageMap::SegmentClearOfOccupied(const Vec3& a_W, const Vec3& b_W) const {
  const map::VoxelMap& m = voxels();
  const VoxelIndex va = m.IndexOf(a_W);
  const VoxelIndex vb = m.IndexOf(b_W);
  const double length = (b_W - a_W).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.5 * config_.voxel_size_m))));
  for (int k = 1; k < steps; ++k) {
    const VoxelIndex v = m.IndexOf(a_W + (b_W - a_W) * (static_cast<double>(k) / steps));
    if (v == va || v == vb || !m.Contains(v)) continue;
    if (m.IsOccupied(v)) return false;
  }
  return true;
}

}  // namespace si::coverage
