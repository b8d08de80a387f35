#include "map/voxel_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/check.h"
#include "map/voxel_traversal.h"

namespace si::map {
namespace {

constexpr double kIndexLimit = 1 << 30;

// floor(v) as an int, clamped so that far or non-finite values never overflow (NaN gives -2^30).
int FloorToIndex(double v) {
  if (!(v > -kIndexLimit)) return -static_cast<int>(kIndexLimit);
  if (!(v < kIndexLimit)) return static_cast<int>(kIndexLimit);
  return FloorInt(v);
}

// Voxels needed to cover `length_m` (a whole number of voxels up to rounding noise is not rounded up).
int VoxelsToCover(double length_m, double voxel_size_m) {
  return static_cast<int>(std::ceil(length_m / voxel_size_m - 1e-9));
}

bool ValidDims(const VoxelIndex& d) {
  return d.x >= 1 && d.y >= 1 && d.z >= 1 && d.x <= kMaxVoxelsPerAxis && d.y <= kMaxVoxelsPerAxis &&
         d.z <= kMaxVoxelsPerAxis;
}

}  // namespace

Status VoxelMapConfig::Validate() const {
  std::ostringstream s;
  if (!std::isfinite(voxel_size_m) || voxel_size_m <= 0.0) {
    s << "voxel_size_m must be > 0, got " << voxel_size_m;
  } else if (!AllFinite(global_min_W_m) || !AllFinite(global_max_W_m) ||
             (global_max_W_m.array() <= global_min_W_m.array()).any()) {
    s << "global_max_W_m must be finite and > global_min_W_m on every axis";
  } else if (((global_max_W_m - global_min_W_m) / voxel_size_m).maxCoeff() > kMaxVoxelsPerAxis) {
    s << "the global map is longer than " << kMaxVoxelsPerAxis << " voxels along an axis";
  } else if (!std::isfinite(ground_clearance_m)) {
    s << "ground_clearance_m must be finite";
  } else if (!std::isfinite(drone_filter_half_size_m) || drone_filter_half_size_m < 0.0) {
    s << "drone_filter_half_size_m must be >= 0, got " << drone_filter_half_size_m;
  } else if (!(hit_margin_m >= 0.0 && hit_margin_m < voxel_size_m / 2.0)) {
    s << "hit_margin_m must be in [0, voxel_size_m / 2), got " << hit_margin_m;
  } else if (submap_padding_voxels < 0 || submap_padding_voxels > 8) {
    s << "submap_padding_voxels must be in [0, 8], got " << submap_padding_voxels;
  } else {
    return Ok{};
  }
  return Error{"voxel map config: " + s.str()};
}

VoxelMapConfig FitGlobalMap(VoxelMapConfig config, const Aabb& site_m, double margin_m) {
  if (site_m.Empty()) return config;
  const Vec3 want_min(site_m.min_m.x() - margin_m, site_m.min_m.y() - margin_m, config.global_min_W_m.z());
  const Vec3 want_max(site_m.max_m.x() + margin_m, site_m.max_m.y() + margin_m,
                      std::max(config.global_max_W_m.z(), site_m.max_m.z() + 2.0 * config.voxel_size_m));
  if ((want_min.array() >= config.global_min_W_m.array()).all() &&
      (want_max.array() <= config.global_max_W_m.array()).all()) {
    return config;
  }
  const double s = config.voxel_size_m;
  const Vec3 old_min = config.global_min_W_m;
  for (int a = 0; a < 3; ++a) {
    // Whole voxels along the axis: the old length, or the site's if longer.
    const double voxels =
        std::max(std::round((config.global_max_W_m[a] - old_min[a]) / s), std::ceil((want_max[a] - want_min[a]) / s));
    if (a == 2) {
      config.global_max_W_m[a] = old_min[a] + voxels * s;
      continue;
    }
    // Centred on the site, moved from the old minimum by a whole number of voxels.
    const double centre = 0.5 * (want_min[a] + want_max[a]);
    const double shift = std::round((centre - 0.5 * voxels * s - old_min[a]) / s);
    config.global_min_W_m[a] = old_min[a] + shift * s;
    config.global_max_W_m[a] = config.global_min_W_m[a] + voxels * s;
  }
  return config;
}

GridFrame GlobalGridFrame(const VoxelMapConfig& config) {
  const Vec3 extent_m = config.global_max_W_m - config.global_min_W_m;
  GridFrame frame;
  frame.p_world_map_m = config.global_min_W_m;
  frame.dims_voxels = {VoxelsToCover(extent_m.x(), config.voxel_size_m),
                       VoxelsToCover(extent_m.y(), config.voxel_size_m),
                       VoxelsToCover(extent_m.z(), config.voxel_size_m)};
  return frame;
}

bool IsNearVehicle(const Vec3& p_W, const Vec3& own_W, std::span<const Vec3> others_W, const VoxelMapConfig& config) {
  const double r = config.drone_filter_half_size_m;
  const auto near = [&](const Vec3& vehicle_W) {
    const Vec3 d = p_W - vehicle_W;
    if (config.drone_filter_shape == DroneFilterShape::kCube) return d.cwiseAbs().maxCoeff() <= r;
    return d.squaredNorm() <= r * r;
  };
  return near(own_W) || std::any_of(others_W.begin(), others_W.end(), near);
}

VoxelMap::VoxelMap(const VoxelMapConfig& config, const GridFrame& frame)
    : config_(config),
      frame_(frame),
      R_map_world_(frame.R_world_map.transpose()),
      inverse_voxel_size_per_m_(1.0 / config.voxel_size_m) {
  SI_CHECK(config.Validate().ok(), "invalid VoxelMapConfig");
  SI_CHECK(ValidDims(frame.dims_voxels), "grid dims must be in [1, kMaxVoxelsPerAxis]");
  SI_CHECK(IsRotation(frame.R_world_map, 1e-4), "R_world_map must be a rotation");  // OrientedBox::Validate's tolerance
  world_bounds_ = ComputeWorldBounds();
  flags_.assign(
      static_cast<std::size_t>(dims().x) * static_cast<std::size_t>(dims().y) * static_cast<std::size_t>(dims().z), 0);
  MarkGround();
}

Aabb VoxelMap::ComputeWorldBounds() const {
  // The eight grid corners bound the grid; the padding covers the rounding of VoxelCoordinate, so that
  // a point this box leaves out is outside the map for Locate and HitVoxels too.
  Aabb b;
  const Vec3 extent_M(dims().x * voxel_size_m(), dims().y * voxel_size_m(), dims().z * voxel_size_m());
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 c_M((corner & 1) != 0 ? extent_M.x() : 0.0, (corner & 2) != 0 ? extent_M.y() : 0.0,
                   (corner & 4) != 0 ? extent_M.z() : 0.0);
    b.Extend(ToWorld(c_M));
  }
  const double pad_m = 1e-6 * (1.0 + extent_M.norm() + frame_.p_world_map_m.cwiseAbs().maxCoeff());
  b.min_m -= Vec3::Constant(pad_m);
  b.max_m += Vec3::Constant(pad_m);
  return b;
}

VoxelMap VoxelMap::Global(const VoxelMapConfig& config) { return VoxelMap(config, GlobalGridFrame(config)); }

VoxelIndex VoxelMap::IndexOf(const Vec3& p_W) const {
  return {FloorToIndex(VoxelCoordinate(p_W, 0)), FloorToIndex(VoxelCoordinate(p_W, 1)),
          FloorToIndex(VoxelCoordinate(p_W, 2))};
}

Vec3 VoxelMap::CenterOf(const VoxelIndex& v) const {
  const Vec3 p_M = (Vec3(v.x, v.y, v.z) + Vec3::Constant(0.5)) * voxel_size_m();
  return ToWorld(p_M);
}

std::uint8_t VoxelMap::Flags(const VoxelIndex& v) const {
  SI_CHECK(Contains(v), "voxel index outside the map");
  return flags_[Linear(v)];
}

void VoxelMap::MarkFreeVoxelOccupied(const VoxelIndex& v, std::size_t i) {
  std::uint8_t& flags = flags_[i];
  flags = static_cast<std::uint8_t>((flags | kOccupied) & ~kInteresting);
  for (const VoxelIndex& offset : FaceNeighbours()) {
    const VoxelIndex n = v + offset;
    if (!Contains(n)) continue;
    std::uint8_t& neighbour = flags_[Linear(n)];
    if ((neighbour & (kOccupied | kVisited)) == 0) neighbour |= kInteresting;
  }
}

void VoxelMap::MarkVisited(const VoxelIndex& v) {
  SI_CHECK(Contains(v), "voxel index outside the map");
  std::uint8_t& flags = flags_[Linear(v)];
  flags = static_cast<std::uint8_t>((flags | kVisited) & ~kInteresting);
}

bool VoxelMap::MarkSeen(const VoxelIndex& v) {
  SI_CHECK(Contains(v), "voxel index outside the map");
  std::uint8_t& flags = flags_[Linear(v)];
  if ((flags & kSeen) != 0) return false;
  flags |= kSeen;
  return true;
}

std::array<double, 3> VoxelMap::VoxelCoordinates(const Vec3& p_W) const {
  return {VoxelCoordinate(p_W, 0), VoxelCoordinate(p_W, 1), VoxelCoordinate(p_W, 2)};
}

int VoxelMap::CarveRay(const Vec3& origin_W, const Vec3& point_W, std::vector<VoxelIndex>* newly_seen) {
  return CarveSegment(VoxelCoordinates(origin_W), VoxelCoordinates(point_W), newly_seen);
}

int VoxelMap::CarveScan(const Vec3& origin_W, std::span<const Vec3> points_W, std::vector<VoxelIndex>* newly_seen) {
  const std::array<double, 3> a = VoxelCoordinates(origin_W);
  int marked = 0;
  VoxelIndex previous{-1, -1, -1};
  for (const Vec3& p : points_W) {
    const std::array<double, 3> b = VoxelCoordinates(p);
    const VoxelIndex v{FloorToIndex(b[0]), FloorToIndex(b[1]), FloorToIndex(b[2])};  // IndexOf(p)
    if (v == previous) continue;
    previous = v;
    // A segment whose bounding box misses the grid's crosses no voxel (the cheap test first).
    if ((origin_W.cwiseMax(p).array() < world_bounds_.min_m.array()).any() ||
        (origin_W.cwiseMin(p).array() > world_bounds_.max_m.array()).any()) {
      continue;
    }
    marked += CarveSegment(a, b, newly_seen);
  }
  return marked;
}

int VoxelMap::CarveSegment(const std::array<double, 3>& a, const std::array<double, 3>& b,
                           std::vector<VoxelIndex>* newly_seen) {
  if (!std::isfinite(b[0]) || !std::isfinite(b[1]) || !std::isfinite(b[2])) return 0;
  // The hit voxel ends the walk and is not marked (outside the grid, the walk never meets it).
  const VoxelIndex hit{FloorInt(std::clamp(b[0], -2.0, dims().x + 1.0)),
                       FloorInt(std::clamp(b[1], -2.0, dims().y + 1.0)),
                       FloorInt(std::clamp(b[2], -2.0, dims().z + 1.0))};
  std::uint8_t* const flags = flags_.data();
  int marked = 0;
  TraverseSegment(
      Vec3(a[0], a[1], a[2]), Vec3(b[0], b[1], b[2]),
      [&](const VoxelIndex& v) {
        if (v == hit) return false;
        std::uint8_t& f = flags[Linear(v)];
        if ((f & kSeen) == 0) {
          f |= kSeen;
          ++marked;
          if (newly_seen != nullptr) newly_seen->push_back(v);
        }
        return true;
      },
      dims());
  return marked;
}

int VoxelMap::HitVoxels(const Vec3& p_W, std::array<VoxelIndex, 8>& out) const {
  VoxelIndex v;
  if (config_.hit_margin_m <= 0.0) {
    if (!Locate(p_W, &v)) return 0;
    out[0] = v;
    return 1;
  }
  // Per axis, the voxel of the point and the neighbour whose face is within the margin (if any). A
  // point outside the map marks nothing, as with no margin.
  const double margin = config_.hit_margin_m / config_.voxel_size_m;
  std::array<std::array<int, 2>, 3> options{};
  std::array<int, 3> counts{};
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const double c = VoxelCoordinate(p_W, static_cast<int>(axis));
    const int dim = axis == 0 ? dims().x : (axis == 1 ? dims().y : dims().z);
    if (!(c >= 0.0 && c < dim)) return 0;  // also rejects NaN
    const int i = static_cast<int>(c);
    const double frac = c - i;
    options[axis][0] = i;
    counts[axis] = 1;
    const int n = frac < margin ? i - 1 : (frac > 1.0 - margin ? i + 1 : i);
    if (n != i && n >= 0 && n < dim) options[axis][static_cast<std::size_t>(counts[axis]++)] = n;
  }
  int written = 0;
  for (int a = 0; a < counts[0]; ++a) {
    for (int b = 0; b < counts[1]; ++b) {
      for (int c = 0; c < counts[2]; ++c) {
        out[static_cast<std::size_t>(written++)] = {options[0][static_cast<std::size_t>(a)],
                                                    options[1][static_cast<std::size_t>(b)],
                                                    options[2][static_cast<std::size_t>(c)]};
      }
    }
  }
  return written;
}

bool VoxelMap::InsertPoint(const Vec3& p_W, std::vector<VoxelIndex>* newly_occupied) {
  std::array<VoxelIndex, 8> hits;
  const int n = HitVoxels(p_W, hits);
  for (int i = 0; i < n; ++i) {
    if (MarkOccupied(hits[static_cast<std::size_t>(i)]) && newly_occupied != nullptr)
      newly_occupied->push_back(hits[static_cast<std::size_t>(i)]);
  }
  return n > 0;
}

ScanInsertStats VoxelMap::InsertScan(std::span<const Vec3> points_W, const Vec3& own_position_W,
                                     std::span<const Vec3> other_vehicles_W, std::vector<VoxelIndex>* newly_occupied) {
  ScanInsertStats stats;
  for (const Vec3& p : points_W) {
    if (IsNearVehicle(p, own_position_W, other_vehicles_W, config_)) {
      ++stats.points_near_vehicles;
      continue;
    }
    std::array<VoxelIndex, 8> hits;
    const int n = HitVoxels(p, hits);
    if (n == 0) ++stats.points_outside;
    for (int i = 0; i < n; ++i) {
      const VoxelIndex& v = hits[static_cast<std::size_t>(i)];
      if (!MarkOccupied(v)) continue;
      ++stats.newly_occupied;
      if (newly_occupied != nullptr) newly_occupied->push_back(v);
    }
  }
  return stats;
}

std::vector<VoxelIndex> VoxelMap::OccupiedVoxels() const { return VoxelsWith(kOccupied); }
std::vector<VoxelIndex> VoxelMap::InterestingVoxels() const { return VoxelsWith(kInteresting); }
std::vector<VoxelIndex> VoxelMap::SeenVoxels() const { return VoxelsWith(kSeen); }

std::vector<VoxelIndex> VoxelMap::VoxelsWith(std::uint8_t flag) const {
  // The storage order (x fastest, then y, then z) is ascending VoxelIndex order.
  std::vector<VoxelIndex> out;
  std::size_t i = 0;
  for (int z = 0; z < dims().z; ++z) {
    for (int y = 0; y < dims().y; ++y) {
      for (int x = 0; x < dims().x; ++x, ++i) {
        if ((flags_[i] & flag) != 0) out.push_back({x, y, z});
      }
    }
  }
  return out;
}

void VoxelMap::MarkGround() {
  // Ground voxels are occupied without making their neighbours interesting: the ground is not a
  // structure to inspect. Centre z is affine in the index: z_first + (x, y, z) . z_per_voxel.
  const Vec3 z_per_voxel = frame_.R_world_map.row(2).transpose() * voxel_size_m();
  const double z_first = frame_.p_world_map_m.z() + 0.5 * z_per_voxel.sum();
  const std::size_t layer_size = static_cast<std::size_t>(dims().x) * static_cast<std::size_t>(dims().y);
  const bool horizontal_layers = z_per_voxel.x() == 0.0 && z_per_voxel.y() == 0.0;  // the global map
  std::size_t i = 0;
  for (int z = 0; z < dims().z; ++z) {
    if (horizontal_layers) {
      if (z_first + z * z_per_voxel.z() < config_.ground_clearance_m) {
        std::fill_n(flags_.begin() + static_cast<std::ptrdiff_t>(i), layer_size, kOccupied);
      }
      i += layer_size;
      continue;
    }
    for (int y = 0; y < dims().y; ++y) {
      for (int x = 0; x < dims().x; ++x, ++i) {
        const double centre_z = z_first + x * z_per_voxel.x() + y * z_per_voxel.y() + z * z_per_voxel.z();
        if (centre_z < config_.ground_clearance_m) flags_[i] = kOccupied;
      }
    }
  }
}

}  // namespace si::map
