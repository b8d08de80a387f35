#pragma once
// Ours (not in cyclops.md): a fine voxel map around a drone's spawn, for leaving it. The 6 m lattice
// cannot say that a canopy at 7.7 m over the spawns leaves room to fly out beneath it, nor that the
// column above a spawn is free (the take-off used to climb into it unseen). Voxels are unknown, seen
// free (a lidar ray crossed them) or occupied (a lidar point). Explorers fill theirs from their own
// scans and share it; photographers (no lidar) adopt what they hear. A breadth-first search on it leads
// a drone from its spawn to the nearest voxel from which the lattice takes over, only through voxels
// seen free (or whose lattice cell is known free) and clear of points and of the drones in sight.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "core/math.h"

namespace si::cyclops {

namespace msg {
// An explorer's escape map (ours): its box and 2 bits per voxel.
struct EscapeMap {
  static constexpr const char* kTypeName = "cyclops.escape_map";
  Vec3 origin_m = Vec3::Zero();
  std::array<int, 3> size = {0, 0, 0};
  double voxel_m = 1.0;
  std::vector<std::uint8_t> state;  // one per voxel: 0 unknown, 1 free, 2 occupied
  [[nodiscard]] std::size_t EncodedSizeBytes() const { return 3 * 4 + 3 * 2 + 4 + (state.size() * 2 + 7) / 8; }
};
}  // namespace msg

class EscapeMap {
 public:
  enum : std::uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

  EscapeMap() = default;
  // A box centred (horizontally) on `centre_m`, from half a voxel below it up `height_m`; `centre_m`
  // is a voxel centre.
  EscapeMap(const Vec3& centre_m, double voxel_m, double half_width_m, double height_m);

  [[nodiscard]] bool Empty() const { return state_.empty(); }
  [[nodiscard]] int Count() const { return size_[0] * size_[1] * size_[2]; }
  [[nodiscard]] std::optional<int> VoxelOf(const Vec3& p_m) const;
  [[nodiscard]] Vec3 Centre(int index) const;
  [[nodiscard]] std::uint8_t State(int index) const { return state_[index]; }

  // A lidar scan: the voxels its rays cross are free, those of its points above `ground_z_m` occupied.
  void AddScan(const Vec3& origin_m, const std::vector<Vec3>& points_m, double ground_z_m);
  // A lidar ray that returned nothing (sim::Lidar::SilentRays): the voxels it crosses from `from_m` to
  // `to_m` along the unit vector `unit` are free.
  void AddSilentRay(const Vec3& origin_m, const Vec3& unit, double from_m, double to_m);
  // Another drone's map, voxel by voxel through its centres (occupied wins, free fills unknown).
  void Merge(const msg::EscapeMap& other);
  [[nodiscard]] msg::EscapeMap Encode() const;

  // The path's next point from `position_m` toward the nearest (fewest steps) voxel with `is_exit`,
  // `lookahead` voxels along (6-connected steps through voxels `passable` and clear: no occupied voxel
  // among its 26 neighbours). None when no exit is reachable. Ties go to the lowest voxel index.
  [[nodiscard]] std::optional<Vec3> NextPoint(const Vec3& position_m, const std::function<bool(int)>& passable,
                                              const std::function<bool(int)>& is_exit, int lookahead) const;

 private:
  void Mark(int index, std::uint8_t state);
  // Narrows [t0, t1] along the ray to the part inside the map's box; false when none is.
  bool Clip(const Vec3& origin_m, const Vec3& unit, double& t0, double& t1) const;
  [[nodiscard]] bool Clear(int index) const;

  Vec3 origin_m_ = Vec3::Zero();
  std::array<int, 3> size_ = {0, 0, 0};
  double voxel_m_ = 1.0;
  std::vector<std::uint8_t> state_;
};

}  // namespace si::cyclops
