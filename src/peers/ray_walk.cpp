#include "peers/ray_walk.h"

#include <cmath>
#include <limits>

namespace si::peers {

void WalkSegment(const Vec3& a, const Vec3& b, const std::function<bool(const map::VoxelIndex&)>& visit,
                 int max_steps) {
  map::VoxelIndex v{static_cast<int>(std::floor(a.x())), static_cast<int>(std::floor(a.y())),
                    static_cast<int>(std::floor(a.z()))};
  const map::VoxelIndex end{static_cast<int>(std::floor(b.x())), static_cast<int>(std::floor(b.y())),
                            static_cast<int>(std::floor(b.z()))};
  const Vec3 d = b - a;
  int step[3];
  double t_max[3];
  double t_delta[3];
  const int cell[3] = {v.x, v.y, v.z};
  for (int i = 0; i < 3; ++i) {
    const double di = d[i];
    if (di > 0) {
      step[i] = 1;
      t_delta[i] = 1.0 / di;
      t_max[i] = (cell[i] + 1 - a[i]) / di;
    } else if (di < 0) {
      step[i] = -1;
      t_delta[i] = -1.0 / di;
      t_max[i] = (cell[i] - a[i]) / di;
    } else {
      step[i] = 0;
      t_delta[i] = std::numeric_limits<double>::infinity();
      t_max[i] = std::numeric_limits<double>::infinity();
    }
  }
  for (int n = 0; n < max_steps; ++n) {
    if (!visit(v)) return;
    if (v == end) return;
    int axis = 0;
    if (t_max[1] < t_max[axis]) axis = 1;
    if (t_max[2] < t_max[axis]) axis = 2;
    if (t_max[axis] > 1.0) return;  // b's voxel reached by rounding; nothing further along the segment
    if (axis == 0) v.x += step[0];
    if (axis == 1) v.y += step[1];
    if (axis == 2) v.z += step[2];
    t_max[axis] += t_delta[axis];
  }
}

}  // namespace si::peers
