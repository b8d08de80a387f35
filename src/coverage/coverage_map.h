#pragma once
// The map every `coverage` vehicle keeps: occupied and seen-free voxels (map::MapSet's global map, so
// that an explorer shares it with map::MapUpdate), laid over the boxes' bounding box grown by the
// config's margins. Explorers build it from their lidar, the others from the updates they receive.
//
// Where a vehicle may fly (Flyable): not occupied, no occupied voxel within `clearance_voxels`
// (Chebyshev), above the minimum altitude, and, near a box (within box_margin_m of one), seen free by
// a lidar ray with no unseen voxel within `unknown_clearance_voxels` (a slab seen only at grazing
// angles has free-looking voxels under it and unseen ones in it). Far from the boxes unseen space counts
// as free: the structure lies in the boxes, and what the lidar did map out there (occupied) is kept
// clear of all the same. But only to fly across or up through (StepFlyable, with
// `far_descent_seen_only`): a step down goes only into space seen free, since roofs and clutter nobody
// mapped lie under the vehicle, where a lidar sweeping about the horizon sees least; below
// `far_unseen_floor_m` (clutter) a step into it goes only up.

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "coverage/coverage_config.h"
#include "map/map_update.h"
#include "world/oriented_box.h"

namespace si::coverage {

using map::VoxelIndex;

class CoverageMap {
 public:
  // The frame depends only on the boxes and the config, so every vehicle's map has the same indices.
  CoverageMap(const CoverageConfig& config, std::span<const OrientedBox> boxes);

  [[nodiscard]] const map::VoxelMap& voxels() const { return maps_.global(); }
  [[nodiscard]] const map::MapSet& maps() const { return maps_; }

  // Explorer: one lidar scan (drone filter around `own` and `others`); the voxel events it caused are
  // appended to `events` (for map::MapShareTracker).
  void InsertScan(std::span<const Vec3> points_W, const Vec3& origin_W, const Vec3& own_W,
                  std::span<const Vec3> others_W, std::vector<map::MapVoxel>* events);
  // Follower: an explorer's update. False if it was not applied whole (it must not be acknowledged).
  bool Apply(const map::MapUpdate& update);
  // A vehicle is where it is: its voxel is free space.
  void MarkSeen(const Vec3& p_W);

  // `relaxed`: far from the boxes by the rule without RequireSeenEverywhere.
  [[nodiscard]] bool Flyable(const VoxelIndex& v, bool relaxed = false) const;
  // Far from the boxes too, only space seen free is flyable (a vehicle without a lidar, which cannot
  // see the clutter it would fly into there: `photographers_seen_only`); a search relaxed after failing
  // (the pilot's far_descent_failed_plans) flies unseen space there as before.
  void RequireSeenEverywhere(bool on) { seen_only_ = on; }
  // Clear of everything known occupied (the clearance kept), above the minimum altitude, whether seen
  // or not: where a vehicle outside flyable space may go back into it.
  [[nodiscard]] bool ClearOfOccupied(const VoxelIndex& v) const;
  [[nodiscard]] bool NearBox(const VoxelIndex& v) const { return roi_[Linear(v)] != 0; }
  [[nodiscard]] bool NearObstacle(const VoxelIndex& v) const { return near_[Linear(v)] != 0; }
  // A step from `from` to `to` (both flyable) may be flown: not down into unseen space (see above); a
  // voxel beside one seen free in its layer counts as seen (rays fan out: a staircase of seen voxels
  // down is rarely connected), which brings it no closer to an unmapped surface than clearance_voxels.
  [[nodiscard]] bool StepFlyable(const VoxelIndex& from, const VoxelIndex& to) const;
  // True if every point of the segment (sampled every quarter voxel) lies in a flyable voxel, reached
  // from the previous one by a flyable step (any step, and Flyable relaxed, with `any_descent`).
  [[nodiscard]] bool SegmentFlyable(const Vec3& a_W, const Vec3& b_W, bool any_descent = false) const;
  // True if the segment from a to b crosses no occupied voxel (ends excluded): line of sight on the map.
  [[nodiscard]] bool SegmentClearOfOccupied(const Vec3& a_W, const Vec3& b_W) const;

 private:
  [[nodiscard]] std::size_t Linear(const VoxelIndex& v) const {
    const VoxelIndex& d = voxels().dims();
    return static_cast<std::size_t>(v.x) +
           static_cast<std::size_t>(d.x) * (static_cast<std::size_t>(v.y) + static_cast<std::size_t>(d.y) * v.z);
  }
  void Occupied(const VoxelIndex& v);  // keeps near_ up to date
  void CountUnseenAround();             // unseen_near_ from scratch
  void NewlySeen(const VoxelIndex& v);  // keeps unseen_near_ up to date
  // f(linear index) for every voxel of the map within Chebyshev distance r of v (v included).
  template <typename F>
  void ForEachAround(const VoxelIndex& v, int r, F&& f) const {
    const VoxelIndex& d = voxels().dims();
    for (int z = std::max(0, v.z - r); z <= std::min(d.z - 1, v.z + r); ++z) {
      for (int y = std::max(0, v.y - r); y <= std::min(d.y - 1, v.y + r); ++y) {
        for (int x = std::max(0, v.x - r); x <= std::min(d.x - 1, v.x + r); ++x) f(Linear({x, y, z}));
      }
    }
  }

  CoverageConfig config_;
  map::MapSet maps_;
  std::vector<std::uint8_t> roi_;   // 1: within box_margin_m of a box
  std::vector<std::uint8_t> near_;  // 1: an occupied voxel within clearance_voxels
  // Near a box: how many voxels within unknown_clearance_voxels nobody has seen (they may hold structure).
  std::vector<std::uint8_t> unseen_near_;
  int min_z_index_ = 0;             // voxels below this layer are under the minimum altitude
  int floor_z_index_ = 0;
  bool seen_only_ =
      false;  // RequireSeenEverywhere           // far out, unseen voxels below this layer are entered only upward
};

// The map config of `config` over `boxes` (exposed for tests).
map::VoxelMapConfig CoverageVoxelConfig(const CoverageConfig& config, std::span<const OrientedBox> boxes);

}  // namespace si::coverage
