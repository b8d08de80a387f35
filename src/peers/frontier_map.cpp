#include "peers/frontier_map.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/check.h"
#include "map/voxel_traversal.h"

namespace si::peers {

FrontierMap::FrontierMap(const Vec3& origin_m, const VoxelIndex& dims, double voxel_size_m,
                         std::vector<std::uint8_t> in_scope)
    : origin_m_(origin_m), dims_(dims), shared_dims_(dims), voxel_size_m_(voxel_size_m) {
  SI_CHECK(dims.x > 0 && dims.y > 0 && dims.z > 0 && voxel_size_m > 0, "empty frontier map grid");
  const auto n = static_cast<std::size_t>(dims.x) * static_cast<std::size_t>(dims.y) * static_cast<std::size_t>(dims.z);
  state_.assign(n, 0);
  dormant_.assign(n, 0);
  near_occupied_.assign(n, 0);
  if (in_scope.empty()) in_scope.assign(n, 1);
  SI_CHECK(in_scope.size() == n, "scope mask size");
  in_scope_ = std::move(in_scope);
  in_scope_count_ = static_cast<std::size_t>(std::count(in_scope_.begin(), in_scope_.end(), std::uint8_t{1}));
}

namespace {
struct GridFrame {
  Vec3 origin;
  VoxelIndex dims;
};
GridFrame FrameAround(const std::vector<OrientedBox>& boxes, const FrontierMapConfig& config,
                      const std::optional<Vec3>& spawn_m) {
  SI_CHECK(!boxes.empty(), "a frontier map needs a box");
  Vec3 lo = Vec3::Constant(1e300);
  Vec3 hi = Vec3::Constant(-1e300);
  for (const auto& box : boxes) {
    for (const auto& c : box.Corners()) {
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
    }
  }
  if (spawn_m && spawn_m->allFinite()) {
    lo = lo.cwiseMin(*spawn_m);
    hi = hi.cwiseMax(*spawn_m);
  }
  lo -= Vec3::Constant(config.margin_m);
  hi += Vec3::Constant(config.margin_m);
  const double s = config.voxel_size_m;
  // Origin on a multiple of the voxel size, offset by half a voxel, so that a flat ground at z = 0
  // falls in the middle of a voxel layer rather than on a boundary.
  const Vec3 origin((std::floor(lo.x() / s) - 0.5) * s, (std::floor(lo.y() / s) - 0.5) * s,
                    (std::floor(lo.z() / s) - 0.5) * s);
  const Vec3 extent = (hi - origin) / s;
  return {origin, VoxelIndex{static_cast<int>(std::ceil(extent.x())), static_cast<int>(std::ceil(extent.y())),
                             static_cast<int>(std::ceil(extent.z()))}};
}
}  // namespace

VoxelIndex FrontierMap::GridDims(const std::vector<OrientedBox>& boxes, const FrontierMapConfig& config,
                                 const std::optional<Vec3>& spawn_m) {
  return FrameAround(boxes, config, spawn_m).dims;
}

FrontierMap::FrontierMap(const std::vector<OrientedBox>& boxes, const FrontierMapConfig& config,
                         const std::optional<Vec3>& spawn_m)
    : FrontierMap(FrameAround(boxes, config, spawn_m).origin, FrameAround(boxes, config, spawn_m).dims,
                  config.voxel_size_m) {
  const GridFrame shared = FrameAround(boxes, config, std::nullopt);
  const Vec3 offset = (origin_m_ - shared.origin) / voxel_size_m_;
  shared_offset_ = VoxelIndex{static_cast<int>(std::lround(offset.x())), static_cast<int>(std::lround(offset.y())),
                              static_cast<int>(std::lround(offset.z()))};
  shared_dims_ = shared.dims;
  clearance_voxels_ = std::clamp(config.clearance_voxels, 0, 8);
  in_scope_count_ = 0;
  for (int z = 0; z < dims_.z; ++z) {
    for (int y = 0; y < dims_.y; ++y) {
      for (int x = 0; x < dims_.x; ++x) {
        const VoxelIndex v{x, y, z};
        const Vec3 c = Center(v);
        const bool inside =
            c.z() >= config.min_scope_z_m &&
            std::any_of(boxes.begin(), boxes.end(), [&](const OrientedBox& b) { return b.Contains(c); });
        in_scope_[Index(v)] = inside ? 1 : 0;
        in_scope_count_ += inside ? 1 : 0;
      }
    }
  }
}

VoxelIndex FrontierMap::FromLinear(std::int64_t i) const {
  const std::int64_t x = i % dims_.x;
  const std::int64_t y = (i / dims_.x) % dims_.y;
  const std::int64_t z = i / (static_cast<std::int64_t>(dims_.x) * dims_.y);
  return {static_cast<int>(x), static_cast<int>(y), static_cast<int>(z)};
}

VoxelIndex FrontierMap::IndexOf(const Vec3& p_m) const {
  const Vec3 u = ToVoxelUnits(p_m);
  return {static_cast<int>(std::floor(u.x())), static_cast<int>(std::floor(u.y())),
          static_cast<int>(std::floor(u.z()))};
}

Vec3 FrontierMap::Center(const VoxelIndex& v) const {
  return origin_m_ + voxel_size_m_ * Vec3(v.x + 0.5, v.y + 0.5, v.z + 0.5);
}

bool FrontierMap::IsFrontier(const VoxelIndex& v) const {
  if (!InScope(v) || At(v) != VoxelState::kUnknown || dormant_[Index(v)] != 0) return false;
  for (const auto& o : map::FaceNeighbours()) {
    if (At(v + o) == VoxelState::kFree) return true;
  }
  return false;
}

void FrontierMap::UpdateFrontier(const VoxelIndex& v) {
  if (!InBounds(v)) return;
  if (IsFrontier(v)) {
    frontier_.insert(Linear(v));
  } else {
    frontier_.erase(Linear(v));
  }
}

void FrontierMap::UpdateAround(const VoxelIndex& v) {
  UpdateFrontier(v);
  for (const auto& o : map::FaceNeighbours()) UpdateFrontier(v + o);
}

bool FrontierMap::MarkFree(const VoxelIndex& v) {
  if (!InBounds(v) || state_[Index(v)] != static_cast<std::uint8_t>(VoxelState::kUnknown)) return false;
  state_[Index(v)] = static_cast<std::uint8_t>(VoxelState::kFree);
  known_in_scope_ += in_scope_[Index(v)];
  log_.push_back({Linear(v), VoxelState::kFree});
  UpdateAround(v);
  return true;
}

bool FrontierMap::MarkOccupied(const VoxelIndex& v) {
  if (!InBounds(v) || state_[Index(v)] == static_cast<std::uint8_t>(VoxelState::kOccupied)) return false;
  if (state_[Index(v)] == static_cast<std::uint8_t>(VoxelState::kUnknown)) known_in_scope_ += in_scope_[Index(v)];
  state_[Index(v)] = static_cast<std::uint8_t>(VoxelState::kOccupied);
  log_.push_back({Linear(v), VoxelState::kOccupied});
  const int r = clearance_voxels_;
  for (int dz = -r; dz <= r; ++dz) {
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        const VoxelIndex n = v + VoxelIndex{dx, dy, dz};
        if (InBounds(n))
          near_occupied_[Index(n)] = static_cast<std::uint8_t>(std::min(255, near_occupied_[Index(n)] + 1));
      }
    }
  }
  UpdateAround(v);
  return true;
}

void FrontierMap::SetDormant(const VoxelIndex& v) {
  if (!InBounds(v)) return;
  dormant_[Index(v)] = 1;
  frontier_.erase(Linear(v));
}

std::vector<VoxelIndex> FrontierMap::FrontierVoxels() const {
  std::vector<VoxelIndex> out;
  out.reserve(frontier_.size());
  for (const std::int64_t i : frontier_) out.push_back(FromLinear(i));
  return out;
}

int FrontierMap::CarveRay(const Vec3& from_m, const Vec3& to_m, bool hit) {
  const Vec3 a = ToVoxelUnits(from_m);
  const Vec3 b = ToVoxelUnits(to_m);
  // The hit voxel ends the ray (outside the grid, the walk never meets it).
  std::optional<VoxelIndex> end;
  if (hit && b.allFinite() && (b.array().abs() < 1e9).all()) {
    end = VoxelIndex{map::FloorInt(b.x()), map::FloorInt(b.y()), map::FloorInt(b.z())};
  }
  return map::TraverseSegment(
      a, b,
      [&](const VoxelIndex& v) {
        if (end && v == *end) {
          MarkOccupied(v);
          return false;
        }
        // A ray does not see through an occupied voxel it grazes; free space behind stays unknown.
        if (At(v) == VoxelState::kOccupied) return !hit;
        MarkFree(v);
        return true;
      },
      dims_);
}

void FrontierMap::IntegrateDepth(const sim::DepthImage& image, int pixel_stride) {
  const int stride = std::max(1, pixel_stride);
  for (int row = stride / 2; row < image.height_px; row += stride) {
    for (int col = stride / 2; col < image.width_px; col += stride) {
      Vec3 p;
      if (image.PixelPoint_W(row, col, p)) {
        CarveRay(image.origin_W_m, p, true);
      } else {
        const Vec3 d = image.PixelDirection_C(row, col);
        CarveRay(image.origin_W_m, image.origin_W_m + image.R_world_cam * (d * (image.max_range_m / d.x())), false);
      }
    }
  }
}

}  // namespace si::peers
