#pragma once
// The voxels a straight segment passes through (Amanatides & Woo's 3-D DDA), in order from the start.
// Coordinates are in voxel units: voxel (i, j, k) covers [i, i+1) x [j, j+1) x [k, k+1).

#include <functional>

#include "core/math.h"
#include "map/voxel_index.h"

namespace si::peers {

// Calls visit(v) for every voxel the segment a..b crosses, starting with a's voxel and ending with b's
// (both included). `visit` returns false to stop early. At most max_steps voxels are visited.
void WalkSegment(const Vec3& a_vox, const Vec3& b_vox, const std::function<bool(const map::VoxelIndex&)>& visit,
                 int max_steps = 1 << 20);

}  // namespace si::peers
