#pragma once
// The planner-side voxel map of the seed strategy (docs/caric-rules.md §16.3). It is built only
// from lidar points and map messages, never from the mesh. A map is a bounded, dense grid in its
// own frame M (axis-aligned for the global travel map, rotated for a box's submap); each voxel has
// three flags, occupied / interesting / visited, all false at start except the ground voxels
// (occupied), and a fourth, seen: a lidar ray has crossed the voxel, so it was observed free at
// least once (an addition to the paper's map, which knows only occupied voxels; see CarveRay).
//
// Invariant kept by every mutation: interesting implies free (not occupied) and not visited, so a search
// looking for targets only needs IsInteresting().

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/check.h"
#include "core/error.h"
#include "core/math.h"
#include "map/voxel_index.h"
#include "world/mesh.h"

namespace si::map {

// The shape of the region around a vehicle whose lidar points are dropped (they hit drones, not the
// structure). kCube: |p - v| <= half size along every world axis (the reference's "±2.5 m");
// kSphere: Euclidean distance <= half size.
enum class DroneFilterShape { kCube, kSphere };

struct VoxelMapConfig {
  double voxel_size_m = 2.5;
  // The global travel map: the axis-aligned world box [min, max] (reference: centred at the origin,
  // ±200 m in x/y, ±100 m in z: 160 x 160 x 80 voxels at 2.5 m).
  Vec3 global_min_W_m = Vec3(-200.0, -200.0, -100.0);
  Vec3 global_max_W_m = Vec3(200.0, 200.0, 100.0);
  // Voxels whose centre has world z strictly below this are occupied from the start (the ground and
  // below). With the reference frame, voxel [0, 2.5) m is centred at exactly 1.25 m and stays free.
  double ground_clearance_m = 1.25;
  // A lidar point also marks the neighbouring voxels it lies within this distance of (along each map
  // axis; up to 8 voxels). 0 is the paper's rule (the point's voxel only). A margin keeps structure
  // that only grazes a voxel from leaving it free, so that a vehicle at the voxel centre, or on its
  // way through it, keeps this much more clearance. Must be in [0, voxel_size_m / 2).
  double hit_margin_m = 0.0;
  // Points within this distance of the vehicle itself or of a known neighbour are ignored.
  double drone_filter_half_size_m = 2.5;
  DroneFilterShape drone_filter_shape = DroneFilterShape::kCube;
  // Voxels of padding added around a box on each side of its submap (seed strategy: 1-2).
  int submap_padding_voxels = 1;

  // Voxel size > 0, global max > min, each axis at most kMaxVoxelsPerAxis voxels, filter >= 0, padding
  // in [0, 8].
  [[nodiscard]] Status Validate() const;
};

// The global map of `config` moved, and grown where needed, to hold `site_m` (the boxes, spawns and GCS
// of a mission) with `margin_m` to spare on every horizontal side and two voxels above. A site that already lies
// inside with that margin leaves the config as it is (the reference's ±200 m around the origin holds
// every CARIC site), so a map fitted this way only differs where the fixed one would fail: a site far
// from the origin or larger than the map. The map moves by whole voxels, so voxel centres stay where
// they were, and keeps its z range unless the site is taller.
[[nodiscard]] VoxelMapConfig FitGlobalMap(VoxelMapConfig config, const Aabb& site_m, double margin_m);

// Indices are sent as int16 (map_update.h): no map may be longer than this along an axis.
constexpr int kMaxVoxelsPerAxis = 32767;

// Where a grid lies in the world: p_W = R_world_map * p_M + p_world_map_m, with p_M = 0 the minimum
// corner of voxel (0, 0, 0); voxel (i, j, k) covers p_M in [i, i+1) x [j, j+1) x [k, k+1) voxel sizes.
struct GridFrame {
  Mat3 R_world_map = Mat3::Identity();  // columns: the map axes in the world frame
  Vec3 p_world_map_m = Vec3::Zero();
  VoxelIndex dims_voxels;  // voxel count along each map axis, each >= 1
};

// The global travel map's frame: axis-aligned, covering [global_min, global_max] (rounded up to whole
// voxels at the max side).
[[nodiscard]] GridFrame GlobalGridFrame(const VoxelMapConfig& config);

// True if p lies within the drone filter (config) of `own_W` or of any of `others_W`.
[[nodiscard]] bool IsNearVehicle(const Vec3& p_W, const Vec3& own_W, std::span<const Vec3> others_W,
                                 const VoxelMapConfig& config);

struct ScanInsertStats {
  std::size_t points_near_vehicles = 0;  // dropped by the drone filter
  std::size_t points_outside = 0;        // outside the map(s)
  std::size_t newly_occupied = 0;        // voxels that went from free to occupied
};

class VoxelMap {
 public:
  // The config must be valid (Validate()); the frame's dims must be >= 1 and <= kMaxVoxelsPerAxis.
  VoxelMap(const VoxelMapConfig& config, const GridFrame& frame);
  // The global travel map of `config`.
  [[nodiscard]] static VoxelMap Global(const VoxelMapConfig& config);

  [[nodiscard]] const VoxelMapConfig& config() const { return config_; }
  [[nodiscard]] const GridFrame& frame() const { return frame_; }
  [[nodiscard]] double voxel_size_m() const { return config_.voxel_size_m; }
  [[nodiscard]] const VoxelIndex& dims() const { return frame_.dims_voxels; }
  [[nodiscard]] std::size_t VoxelCount() const { return flags_.size(); }

  // --- Frames and indices ---
  [[nodiscard]] Vec3 ToMap(const Vec3& p_W) const { return R_map_world_ * (p_W - frame_.p_world_map_m); }
  [[nodiscard]] Vec3 ToWorld(const Vec3& p_M) const { return frame_.R_world_map * p_M + frame_.p_world_map_m; }
  [[nodiscard]] bool Contains(const VoxelIndex& v) const {
    return v.x >= 0 && v.y >= 0 && v.z >= 0 && v.x < dims().x && v.y < dims().y && v.z < dims().z;
  }
  // A world-axis-aligned box around the grid (padded for rounding): a point outside it is outside the
  // map (Locate and HitVoxels find nothing); a point inside may still be outside a rotated grid.
  [[nodiscard]] const Aabb& world_bounds() const { return world_bounds_; }
  [[nodiscard]] bool InWorldBounds(const Vec3& p_W) const {
    return (p_W.array() >= world_bounds_.min_m.array()).all() && (p_W.array() <= world_bounds_.max_m.array()).all();
  }
  // The voxel containing p; it may lie outside the map (check with Contains). Far or non-finite points
  // give an index clamped to ±2^30, still outside.
  [[nodiscard]] VoxelIndex IndexOf(const Vec3& p_W) const;
  // The hot path of insertion: true and the voxel containing p if it is inside the map. The same answer
  // as Contains(IndexOf(p)), without floor and stopping at the first axis outside.
  [[nodiscard]] bool Locate(const Vec3& p_W, VoxelIndex* v) const {
    const double z = VoxelCoordinate(p_W, 2);
    if (!(z >= 0.0 && z < dims().z)) return false;  // also rejects NaN
    const double x = VoxelCoordinate(p_W, 0);
    if (!(x >= 0.0 && x < dims().x)) return false;
    const double y = VoxelCoordinate(p_W, 1);
    if (!(y >= 0.0 && y < dims().y)) return false;
    *v = {static_cast<int>(x), static_cast<int>(y), static_cast<int>(z)};  // truncation = floor here
    return true;
  }
  // The voxels a lidar point marks (its own and, with hit_margin_m, those within the margin), inside the
  // map only; returns how many were written to `out`. 0 when the point is outside the map.
  int HitVoxels(const Vec3& p_W, std::array<VoxelIndex, 8>& out) const;
  // The voxel's centre in the world frame (any index, inside or not).
  [[nodiscard]] Vec3 CenterOf(const VoxelIndex& v) const;

  // --- Attributes (the index must be inside the map, else SI_CHECK throws) ---
  [[nodiscard]] bool IsOccupied(const VoxelIndex& v) const { return (Flags(v) & kOccupied) != 0; }
  [[nodiscard]] bool IsInteresting(const VoxelIndex& v) const { return (Flags(v) & kInteresting) != 0; }
  [[nodiscard]] bool IsVisited(const VoxelIndex& v) const { return (Flags(v) & kVisited) != 0; }
  [[nodiscard]] bool IsSeen(const VoxelIndex& v) const { return (Flags(v) & kSeen) != 0; }
  // Inside the map and not occupied (an index outside the map is not free).
  [[nodiscard]] bool IsFree(const VoxelIndex& v) const { return Contains(v) && (flags_[Linear(v)] & kOccupied) == 0; }

  // The insertion rule: marks v occupied (and no longer interesting) and makes each of its 6 face
  // neighbours inside the map that is free and not visited interesting. Returns true if v was free; an
  // already occupied voxel (ground included) changes nothing, so the result does not depend on the
  // order in which voxels become occupied.
  bool MarkOccupied(const VoxelIndex& v) {
    SI_CHECK(Contains(v), "voxel index outside the map");
    const std::size_t i = Linear(v);
    if ((flags_[i] & kOccupied) != 0) return false;  // the common case of a scan: inline
    MarkFreeVoxelOccupied(v, i);
    return true;
  }
  // A vehicle entered v: visited, no longer interesting.
  void MarkVisited(const VoxelIndex& v);
  // v was observed free (a ray crossed it, or a vehicle is in it). Returns true if it was not seen
  // before. Occupancy is unaffected: an occupied voxel that is also seen stays occupied.
  bool MarkSeen(const VoxelIndex& v);

  // The free-space part of a lidar return: marks seen every voxel of this map that the segment from the
  // sensor origin to the point crosses, except the point's own voxel (the hit). The part of the segment
  // outside the map is ignored. Newly seen voxels are appended to `newly_seen` (may be null) in order
  // from the origin; returns how many there were.
  int CarveRay(const Vec3& origin_W, const Vec3& point_W, std::vector<VoxelIndex>* newly_seen);
  // CarveRay from one origin to each point in turn, skipping a point in the same voxel as the previous
  // one (which can only leave a voxel unseen, never mark one wrongly). Returns how many were newly seen.
  int CarveScan(const Vec3& origin_W, std::span<const Vec3> points_W, std::vector<VoxelIndex>* newly_seen);

  // Inserts one lidar point (no drone filter). Returns true if it fell inside the map; appends its
  // voxel to `newly_occupied` (may be null) if that voxel went from free to occupied.
  bool InsertPoint(const Vec3& p_W, std::vector<VoxelIndex>* newly_occupied);
  // Inserts a scan: drops the points near the vehicles (IsNearVehicle), inserts the others in order.
  // Newly occupied voxels are appended to `newly_occupied` (may be null) in the order of the points.
  ScanInsertStats InsertScan(std::span<const Vec3> points_W, const Vec3& own_position_W,
                             std::span<const Vec3> other_vehicles_W, std::vector<VoxelIndex>* newly_occupied);

  // Every occupied voxel (ground included), in ascending VoxelIndex order (z, then y, then x).
  [[nodiscard]] std::vector<VoxelIndex> OccupiedVoxels() const;
  // Every interesting voxel, in the same order.
  [[nodiscard]] std::vector<VoxelIndex> InterestingVoxels() const;
  // Every seen voxel, in the same order.
  [[nodiscard]] std::vector<VoxelIndex> SeenVoxels() const;

 private:
  static constexpr std::uint8_t kOccupied = 1;
  static constexpr std::uint8_t kInteresting = 2;
  static constexpr std::uint8_t kVisited = 4;
  static constexpr std::uint8_t kSeen = 8;

  [[nodiscard]] std::size_t Linear(const VoxelIndex& v) const {
    return static_cast<std::size_t>(v.x) +
           static_cast<std::size_t>(dims().x) *
               (static_cast<std::size_t>(v.y) + static_cast<std::size_t>(dims().y) * static_cast<std::size_t>(v.z));
  }
  // p's coordinate along map axis `axis` in voxels. IndexOf and Locate share this one expression so
  // that they agree on points at voxel boundaries.
  [[nodiscard]] double VoxelCoordinate(const Vec3& p_W, int axis) const {
    const Vec3& o = frame_.p_world_map_m;
    return (R_map_world_(axis, 0) * (p_W.x() - o.x()) + R_map_world_(axis, 1) * (p_W.y() - o.y()) +
            R_map_world_(axis, 2) * (p_W.z() - o.z())) *
           inverse_voxel_size_per_m_;
  }
  [[nodiscard]] std::array<double, 3> VoxelCoordinates(const Vec3& p_W) const;
  // CarveRay between two points given in voxel coordinates.
  int CarveSegment(const std::array<double, 3>& a, const std::array<double, 3>& b, std::vector<VoxelIndex>* newly_seen);
  [[nodiscard]] Aabb ComputeWorldBounds() const;
  // MarkOccupied's rule for a free voxel v at flags_[i].
  void MarkFreeVoxelOccupied(const VoxelIndex& v, std::size_t i);
  [[nodiscard]] std::uint8_t Flags(const VoxelIndex& v) const;
  [[nodiscard]] std::vector<VoxelIndex> VoxelsWith(std::uint8_t flag) const;
  void MarkGround();

  VoxelMapConfig config_;
  GridFrame frame_;
  Mat3 R_map_world_;                 // R_world_map transposed
  double inverse_voxel_size_per_m_;  // 1 / voxel_size_m
  Aabb world_bounds_;
  std::vector<std::uint8_t> flags_;  // one byte of kOccupied | kInteresting | kVisited | kSeen per voxel, x fastest
};

}  // namespace si::map
