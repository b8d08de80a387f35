#pragma once
// The voxels a straight segment crosses, in order from its start (Amanatides & Woo's 3-D DDA). The one
// traversal of the project: free-space carving in map::VoxelMap, the peers' frontier map and their
// check of the path ahead all walk with it.
//
// Coordinates are in voxel units: voxel (i, j, k) covers [i, i+1) x [j, j+1) x [k, k+1).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <utility>

#include "core/math.h"
#include "map/voxel_index.h"

namespace si::map {

// std::floor(v) as an int for |v| < 2^31, exactly, without the libm call that the baseline x86-64
// target makes of std::floor (truncation rounds towards zero: one down for negative non-integers).
inline int FloorInt(double v) {
  const int i = static_cast<int>(v);
  return v < i ? i - 1 : i;
}

namespace detail {

// The walk; kClip: on the grid [0, grid) only.
template <bool kClip, typename Visit>
inline int Traverse(const Vec3& a, const Vec3& b, Visit& visit, const VoxelIndex& grid) {
  constexpr double kLimit = 1 << 30;
  constexpr std::int64_t kMaxSteps = std::int64_t{1} << 24;
  const std::array<int, 3> dim{grid.x, grid.y, grid.z};
  std::array<double, 3> d{};
  double t_enter = 0.0;
  double t_leave = 1.0;
  for (std::size_t i = 0; i < 3; ++i) {
    if (!std::isfinite(a[i]) || !std::isfinite(b[i])) return 0;
    d[i] = b[i] - a[i];
    if constexpr (!kClip) {
      if (std::abs(a[i]) > kLimit || std::abs(b[i]) > kLimit) return 0;
      continue;
    }
    if (d[i] == 0.0) {
      if (a[i] < 0.0 || a[i] >= dim[i]) return 0;
      continue;
    }
    double t0 = (0.0 - a[i]) / d[i];
    double t1 = (dim[i] - a[i]) / d[i];
    if (t0 > t1) std::swap(t0, t1);
    t_enter = std::max(t_enter, t0);
    t_leave = std::min(t_leave, t1);
  }
  if (kClip && t_enter >= t_leave) return 0;

  std::array<int, 3> v{};
  std::array<int, 3> step{};
  std::array<double, 3> t_max{};
  std::array<double, 3> t_delta{};
  // b's voxel, where the walk ends, unless b lies outside the grid (the walk then ends where the
  // segment leaves it).
  std::array<int, 3> end{};
  bool end_inside = true;
  // At most one voxel per step: the bound only guards against rounding (and very long segments).
  std::int64_t max_steps = 3;
  for (std::size_t i = 0; i < 3; ++i) {
    if constexpr (kClip) {
      v[i] = std::clamp(FloorInt(a[i] + t_enter * d[i]), 0, dim[i] - 1);  // inside the grid up to rounding
      end[i] = FloorInt(std::clamp(b[i], -1.0, static_cast<double>(dim[i])));
      end_inside = end_inside && end[i] >= 0 && end[i] < dim[i];
      max_steps += dim[i];
    } else {
      v[i] = FloorInt(a[i]);
      end[i] = FloorInt(b[i]);
      max_steps += std::abs(static_cast<std::int64_t>(end[i]) - v[i]);
    }
    if (d[i] > 0.0) {
      step[i] = 1;
      t_max[i] = (v[i] + 1 - a[i]) / d[i];
      t_delta[i] = 1.0 / d[i];
    } else if (d[i] < 0.0) {
      step[i] = -1;
      t_max[i] = (v[i] - a[i]) / d[i];
      t_delta[i] = -1.0 / d[i];
    } else {
      t_max[i] = std::numeric_limits<double>::infinity();
      t_delta[i] = std::numeric_limits<double>::infinity();
    }
  }
  max_steps = std::min<std::int64_t>(max_steps, kMaxSteps);
  int visited = 0;
  for (std::int64_t n = 0; n < max_steps; ++n) {
    ++visited;
    if (!visit(VoxelIndex{v[0], v[1], v[2]})) break;
    if (end_inside && v == end) break;
    const std::size_t axis = t_max[1] < t_max[0] ? (t_max[2] < t_max[1] ? 2 : 1) : (t_max[2] < t_max[0] ? 2 : 0);
    if (t_max[axis] >= t_leave) {
      // The segment ends before it enters another voxel. When b lies exactly on a face, edge or corner
      // (or rounding puts it just across one), it is still in b's voxel: that one comes last.
      if (end_inside && v != end) {
        ++visited;
        visit(VoxelIndex{end[0], end[1], end[2]});
      }
      break;
    }
    v[axis] += step[axis];
    if (kClip && (v[axis] < 0 || v[axis] >= dim[axis])) break;
    t_max[axis] += t_delta[axis];
  }
  return visited;
}

}  // namespace detail

// Calls visit(voxel) for a's voxel, then for each voxel the segment a..b enters, in order, through b's
// voxel; `visit` returns false to stop. A voxel counts as entered only at a crossing before b: where b
// lies exactly on a face, edge or corner, b's voxel (the one b belongs to, voxels being half-open) comes
// last, right after the one the segment ends in. Where the segment crosses an edge or a corner on the
// way (a tie between axes), it steps along the earlier axis first (x before y before z). Coordinates
// beyond +-2^30 and non-finite ends walk nothing; at most 2^24 voxels are visited. Returns the number
// of voxels visited (the one whose visit returned false included).
template <typename Visit>
int TraverseSegment(const Vec3& a, const Vec3& b, Visit&& visit) {
  return detail::Traverse<false>(a, b, visit, VoxelIndex{0, 0, 0});
}

// The same on a grid of `grid` voxels: only the part of the segment inside [0, grid) is walked (slab
// clipping), from where it enters the grid to where it leaves (b's voxel last when b is inside); far
// ends are clipped, not refused.
template <typename Visit>
int TraverseSegment(const Vec3& a, const Vec3& b, Visit&& visit, const VoxelIndex& grid) {
  return detail::Traverse<true>(a, b, visit, grid);
}

}  // namespace si::map
