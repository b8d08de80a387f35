#pragma once
// The peers' three-state voxel map (FUEL-like): every voxel is unknown, free or occupied. Depth rays
// carve free space up to their return (which becomes occupied) or up to the camera's range. The grid
// covers the boxes' axis-aligned bounds plus a margin; only voxels whose centre lies inside a box are
// "in scope" (explored, and frontiers). A frontier voxel is an in-scope unknown voxel with a free face
// neighbour that has not been set dormant (seen from its viewpoint and still unknown: an interior).
//
// Every vehicle builds the same grid from the boxes alone, so voxel indices are shared between them.
// Occupied is final (the world is static); free never overwrites occupied.

#include <cstdint>
#include <optional>
#include <set>
#include <vector>

#include "core/math.h"
#include "map/voxel_index.h"
#include "sim/depth_camera.h"
#include "world/oriented_box.h"

namespace si::peers {

using map::VoxelIndex;

enum class VoxelState : std::uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

struct FrontierMapConfig {
  double voxel_size_m = 1.0;
  double margin_m = 15.0;  // grid beyond the boxes' bounds on every side
  // Voxels whose centre is lower are never in scope: the ground (z = 0 in CARIC's worlds, where every
  // vehicle starts) would otherwise be an endless frontier under the boxes that reach into it.
  double min_scope_z_m = 1.0;
  // Voxels within this many voxels (Chebyshev) of an occupied one are not flown through. Ours: 2 (1 let
  // drones turning between 1 m voxels next to a surface brush it: random structures lost 43 vehicles
  // of three peers).
  int clearance_voxels = 2;
};

struct MapChange {
  std::int64_t voxel = 0;  // linear index
  VoxelState state = VoxelState::kUnknown;
};

class FrontierMap {
 public:
  // The grid around `boxes` (at least one); GridDims first tells how large it would be. `spawn_m`: the
  // grid also reaches margin_m around this point (the vehicle's own start), so that the vehicle maps
  // where it takes off. The voxels stay on the boxes' lattice: indices in the shared frame (the boxes'
  // grid, the same for every vehicle) are ToShared(v), whatever each vehicle's spawn.
  FrontierMap(const std::vector<OrientedBox>& boxes, const FrontierMapConfig& config,
              const std::optional<Vec3>& spawn_m = std::nullopt);
  static VoxelIndex GridDims(const std::vector<OrientedBox>& boxes, const FrontierMapConfig& config,
                             const std::optional<Vec3>& spawn_m = std::nullopt);
  // Voxel indices travel as int16 in messages, and the map stays below 1 GiB.
  static constexpr int kMaxVoxelsPerAxis = 32767;
  static constexpr std::int64_t kMaxVoxels = std::int64_t{1} << 28;
  // A bare grid (tests): origin, size in voxels; every voxel in scope unless `in_scope` is given.
  FrontierMap(const Vec3& origin_m, const VoxelIndex& dims, double voxel_size_m,
              std::vector<std::uint8_t> in_scope = {});

  [[nodiscard]] const VoxelIndex& dims() const { return dims_; }
  [[nodiscard]] double voxel_size_m() const { return voxel_size_m_; }
  [[nodiscard]] const Vec3& origin_m() const { return origin_m_; }
  [[nodiscard]] VoxelIndex ToShared(const VoxelIndex& v) const { return v + shared_offset_; }
  [[nodiscard]] VoxelIndex FromShared(const VoxelIndex& v) const { return v - shared_offset_; }
  [[nodiscard]] const VoxelIndex& shared_dims() const { return shared_dims_; }
  [[nodiscard]] bool InBounds(const VoxelIndex& v) const {
    return v.x >= 0 && v.y >= 0 && v.z >= 0 && v.x < dims_.x && v.y < dims_.y && v.z < dims_.z;
  }
  [[nodiscard]] std::int64_t Linear(const VoxelIndex& v) const {
    return (static_cast<std::int64_t>(v.z) * dims_.y + v.y) * dims_.x + v.x;
  }
  [[nodiscard]] VoxelIndex FromLinear(std::int64_t i) const;
  [[nodiscard]] VoxelIndex IndexOf(const Vec3& p_m) const;  // may be out of bounds
  [[nodiscard]] Vec3 Center(const VoxelIndex& v) const;
  // Point in voxel units (the frame of map::TraverseSegment).
  [[nodiscard]] Vec3 ToVoxelUnits(const Vec3& p_m) const { return (p_m - origin_m_) / voxel_size_m_; }

  [[nodiscard]] VoxelState At(const VoxelIndex& v) const {
    return InBounds(v) ? static_cast<VoxelState>(state_[Index(v)]) : VoxelState::kUnknown;
  }
  [[nodiscard]] bool InScope(const VoxelIndex& v) const { return InBounds(v) && in_scope_[Index(v)] != 0; }
  // An occupied voxel among the 26 neighbours or the voxel itself.
  [[nodiscard]] bool NearOccupied(const VoxelIndex& v) const { return InBounds(v) && near_occupied_[Index(v)] > 0; }
  [[nodiscard]] int clearance_voxels() const { return clearance_voxels_; }

  // Returns true if the voxel changed. Changes are logged (see log()).
  bool MarkFree(const VoxelIndex& v);
  bool MarkOccupied(const VoxelIndex& v);
  void SetDormant(const VoxelIndex& v);

  // Carves free voxels from `from_m` to `to_m`; the last voxel becomes occupied when `hit`. Clipped to
  // the grid. Returns the number of voxels visited.
  int CarveRay(const Vec3& from_m, const Vec3& to_m, bool hit);
  // Every `pixel_stride`-th pixel of each `pixel_stride`-th row.
  void IntegrateDepth(const sim::DepthImage& image, int pixel_stride);

  [[nodiscard]] bool IsFrontier(const VoxelIndex& v) const;
  [[nodiscard]] const std::set<std::int64_t>& frontier() const { return frontier_; }
  [[nodiscard]] std::vector<VoxelIndex> FrontierVoxels() const;

  // Every change this map made, in order (own sensing and received updates alike).
  [[nodiscard]] const std::vector<MapChange>& log() const { return log_; }
  [[nodiscard]] std::size_t InScopeCount() const { return in_scope_count_; }
  // In-scope voxels known (free or occupied).
  [[nodiscard]] std::size_t KnownInScope() const { return known_in_scope_; }

 private:
  [[nodiscard]] std::size_t Index(const VoxelIndex& v) const { return static_cast<std::size_t>(Linear(v)); }
  void UpdateFrontier(const VoxelIndex& v);
  void UpdateAround(const VoxelIndex& v);

  Vec3 origin_m_ = Vec3::Zero();
  VoxelIndex dims_;
  VoxelIndex shared_offset_{0, 0, 0};  // own index + this = the shared frame's
  VoxelIndex shared_dims_;
  double voxel_size_m_ = 1.0;
  std::vector<std::uint8_t> state_;
  std::vector<std::uint8_t> in_scope_;
  std::vector<std::uint8_t> dormant_;
  std::vector<std::uint8_t> near_occupied_;
  int clearance_voxels_ = 1;  // the bare grid's; FrontierMapConfig::clearance_voxels otherwise
  std::set<std::int64_t> frontier_;
  std::vector<MapChange> log_;
  std::size_t in_scope_count_ = 0;
  std::size_t known_in_scope_ = 0;
};

}  // namespace si::peers
