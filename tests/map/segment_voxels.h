#pragma once
// Test oracle: the voxels a segment crosses, by brute force (voxel units: voxel (i, j, k) covers
// [i, i+1) x [j, j+1) x [k, k+1)).

#include <algorithm>
#include <cmath>
#include <set>

#include "core/math.h"
#include "map/voxel_index.h"

namespace si::map::testing {

// Does segment a..b intersect the open cube (v, v + 1)? (slab test)
inline bool SegmentHitsVoxel(const Vec3& a, const Vec3& b, const VoxelIndex& v) {
  double t0 = 0.0;
  double t1 = 1.0;
  const Vec3 d = b - a;
  const double lo[3] = {static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)};
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-15) {
      if (a[i] <= lo[i] || a[i] >= lo[i] + 1) return false;
      continue;
    }
    double ta = (lo[i] - a[i]) / d[i];
    double tb = (lo[i] + 1 - a[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 < t1;
}

// The voxels of the block [lo, hi] (corners included) the segment crosses.
inline std::set<VoxelIndex> SegmentVoxels(const Vec3& a, const Vec3& b, const VoxelIndex& lo, const VoxelIndex& hi) {
  std::set<VoxelIndex> out;
  for (int z = lo.z; z <= hi.z; ++z)
    for (int y = lo.y; y <= hi.y; ++y)
      for (int x = lo.x; x <= hi.x; ++x)
        if (SegmentHitsVoxel(a, b, {x, y, z})) out.insert({x, y, z});
  return out;
}

// All the voxels the segment crosses.
inline std::set<VoxelIndex> SegmentVoxels(const Vec3& a, const Vec3& b) {
  const Vec3 lo = a.cwiseMin(b);
  const Vec3 hi = a.cwiseMax(b);
  const auto floor_of = [](const Vec3& p) {
    return VoxelIndex{static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())),
                      static_cast<int>(std::floor(p.z()))};
  };
  return SegmentVoxels(a, b, floor_of(lo), floor_of(hi));
}

}  // namespace si::map::testing
