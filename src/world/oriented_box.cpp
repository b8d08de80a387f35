#include "world/oriented_box.h"

#include <sstream>

namespace si {

bool OrientedBox::Contains(const Vec3& p_W, double margin_m) const {
  const Vec3 local = ToBox(p_W).cwiseAbs();
  return (local.array() <= (0.5 * size_m.array() + margin_m)).all();
}

std::array<Vec3, 8> OrientedBox::Corners() const {
  std::array<Vec3, 8> corners;
  for (int i = 0; i < 8; ++i) {
    const Vec3 sign((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
    corners[static_cast<std::size_t>(i)] = ToWorld(sign.cwiseProduct(size_m));
  }
  return corners;
}

Status OrientedBox::Validate(const std::string& source) const {
  if (!center_m.allFinite()) return Error{source + ": centre is not finite"};
  if (!size_m.allFinite() || (size_m.array() <= 0.0).any()) {
    std::ostringstream s;
    s << source << ": size must be three finite numbers > 0, got [" << size_m.x() << ", " << size_m.y() << ", "
      << size_m.z() << "]";
    return Error{s.str()};
  }
  if (!IsRotation(R_world_box, 1e-4)) return Error{source + ": orientation is not a rotation matrix"};
  return Ok{};
}

}  // namespace si
