#pragma once
// The axis rule of the seed strategy (docs/caric-rules.md §16.2-§16.3), shared by the GCS task-area
// assignment and the submaps: a box's principal axis is its longest side (ties: z, then x, then y, in
// the box's own axes), and its enter/exit pair is the centres of the two faces perpendicular to it.

#include "core/math.h"
#include "world/oriented_box.h"

namespace si::map {

// Sides within this of the longest count as tied (box sizes come from files with a few decimals).
constexpr double kPrincipalAxisTieTolerance_m = 1e-6;

// The box axis (0 = x, 1 = y, 2 = z of R_world_box) along its longest side.
[[nodiscard]] inline int PrincipalAxis(const OrientedBox& box) {
  const double longest_m = box.size_m.maxCoeff();
  if (box.size_m.z() >= longest_m - kPrincipalAxisTieTolerance_m) return 2;
  if (box.size_m.x() >= longest_m - kPrincipalAxisTieTolerance_m) return 0;
  return 1;
}

// Box axis `axis` (0..2) as a world unit vector, pointing from the entry face to the exit face: the
// box axis itself, or its opposite when `reversed`.
[[nodiscard]] inline Vec3 AxisDirection_W(const OrientedBox& box, int axis, bool reversed) {
  const Vec3 axis_W = box.R_world_box.col(axis);
  return reversed ? Vec3(-axis_W) : axis_W;
}
[[nodiscard]] inline Vec3 PrincipalDirection_W(const OrientedBox& box, bool reversed) {
  return AxisDirection_W(box, PrincipalAxis(box), reversed);
}

// The enter/exit pair (p1, p2): the world centres of the faces perpendicular to the principal axis.
// Not reversed: entry on the box's negative side of that axis, exit on the positive side.
struct EntryExit {
  Vec3 entry_W_m = Vec3::Zero();
  Vec3 exit_W_m = Vec3::Zero();
};

// The centres of the faces perpendicular to box axis `axis` (0..2), in the order flown.
[[nodiscard]] inline EntryExit EntryExitAlong(const OrientedBox& box, int axis, bool reversed) {
  const Vec3 half_W = 0.5 * box.size_m[axis] * AxisDirection_W(box, axis, reversed);
  return {box.center_m - half_W, box.center_m + half_W};
}
[[nodiscard]] inline EntryExit EntryExitPair(const OrientedBox& box, bool reversed) {
  return EntryExitAlong(box, PrincipalAxis(box), reversed);
}

}  // namespace si::map
