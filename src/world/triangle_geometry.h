#pragma once
// Exact geometric tests on single triangles, in double precision. Used by the ray caster's callbacks
// (closest point, body overlap) and, as brute-force oracles, by tests.

#include <optional>

#include "core/math.h"

namespace si {

// Möller–Trumbore: distance t >= 0 along `direction` (any length; t is in units of its length) at
// which the ray hits triangle (a, b, c), two-sided.
std::optional<double> IntersectRayTriangle(const Vec3& origin, const Vec3& direction, const Vec3& a,
                                           const Vec3& b, const Vec3& c);

// The point of triangle (a, b, c) closest to p.
Vec3 ClosestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

// True if triangle (a, b, c) touches the closed vertical cylinder with axis through `center`
// (radius r, extending half_height above and below the centre).
bool TriangleTouchesVerticalCylinder(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& center,
                                     double radius, double half_height);

}  // namespace si
