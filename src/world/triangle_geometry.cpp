#include "world/triangle_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace si {

namespace {

using Vec2 = Eigen::Vector2d;

// Rays closer to parallel with the triangle's plane than this (sine of the angle) are misses: the
// Möller–Trumbore determinant is meaningless there.
constexpr double kParallelSine = 1e-12;

// A convex polygon of at most 5 vertices: a triangle clipped by two parallel planes gains at most one
// vertex per plane.
template <class Point>
struct Polygon {
  std::array<Point, 5> vertices;
  std::size_t size = 0;
  void Add(const Point& p) { vertices[size++] = p; }
  [[nodiscard]] const Point& operator[](std::size_t i) const { return vertices[i]; }
  [[nodiscard]] const Point& Next(std::size_t i) const { return vertices[(i + 1) % size]; }
};
using Polygon3 = Polygon<Vec3>;
using Polygon2 = Polygon<Vec2>;

// Sutherland–Hodgman against the closed half-space sign * (z - z_plane) >= 0 (sign = +1 keeps the
// part above the plane, -1 the part below). Crossing points get z = z_plane exactly.
Polygon3 ClipToHalfSpace(const Polygon3& in, double z_plane, double sign) {
  Polygon3 out;
  const auto inside = [&](const Vec3& p) { return sign * (p.z() - z_plane) >= 0.0; };
  const auto crossing = [&](const Vec3& s, const Vec3& e) {
    const double t = (z_plane - s.z()) / (e.z() - s.z());  // s and e are strictly on opposite sides
    Vec3 p = s + t * (e - s);
    p.z() = z_plane;
    return p;
  };
  for (std::size_t i = 0; i < in.size; ++i) {
    const Vec3& s = in[i];
    const Vec3& e = in.Next(i);
    if (inside(e)) {
      if (!inside(s)) out.Add(crossing(s, e));
      out.Add(e);
    } else if (inside(s)) {
      out.Add(crossing(s, e));
    }
  }
  return out;
}

double Cross2(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

double DistanceToSegment2(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length_sq = ab.squaredNorm();
  const double t = length_sq > 0.0 ? std::clamp((p - a).dot(ab) / length_sq, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// True if the origin lies inside the convex polygon `q` (closed). A polygon of zero area (a point or
// a segment) contains nothing that its edges do not: the caller's edge-distance test covers it.
bool ConvexContainsOrigin(const Polygon2& q) {
  double twice_area = 0.0;
  for (std::size_t i = 0; i < q.size; ++i) twice_area += Cross2(q[i], q.Next(i));
  if (twice_area == 0.0) return false;
  const double orientation = twice_area > 0.0 ? 1.0 : -1.0;
  for (std::size_t i = 0; i < q.size; ++i) {
    if (orientation * Cross2(q.Next(i) - q[i], -q[i]) < 0.0) return false;
  }
  return true;
}

Vec3 ClosestPointOnSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length_sq = ab.squaredNorm();
  const double t = length_sq > 0.0 ? std::clamp((p - a).dot(ab) / length_sq, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

// For a triangle of zero area the closest point lies on one of its edges.
Vec3 ClosestPointOnDegenerateTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  Vec3 best = ClosestPointOnSegment(p, a, b);
  for (const Vec3& q : {ClosestPointOnSegment(p, b, c), ClosestPointOnSegment(p, c, a)}) {
    if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
  }
  return best;
}

}  // namespace

std::optional<double> IntersectRayTriangle(const Vec3& origin, const Vec3& direction, const Vec3& a, const Vec3& b,
                                           const Vec3& c) {
  const Vec3 e1 = b - a;
  const Vec3 e2 = c - a;
  const Vec3 p = direction.cross(e2);
  const double det = e1.dot(p);  // = -direction . (e1 x e2)
  if (std::abs(det) <= kParallelSine * direction.norm() * e1.cross(e2).norm()) return std::nullopt;
  const double inv_det = 1.0 / det;
  const Vec3 s = origin - a;
  const double u = s.dot(p) * inv_det;
  if (u < 0.0 || u > 1.0) return std::nullopt;
  const Vec3 q = s.cross(e1);
  const double v = direction.dot(q) * inv_det;
  if (v < 0.0 || u + v > 1.0) return std::nullopt;
  const double t = e2.dot(q) * inv_det;
  if (t < 0.0) return std::nullopt;
  return t;
}

// Ericson, Real-Time Collision Detection, 5.1.5: find the Voronoi region of p (vertex, edge or face)
// from dot products, then project.
Vec3 ClosestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;

  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;

  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);

  // Face region; va + vb + vc is |ab x ac|^2, zero for a degenerate triangle.
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) return ClosestPointOnDegenerateTriangle(p, a, b, c);
  return a + (vb / sum) * ab + (vc / sum) * ac;
}

// The part of the triangle inside the slab |z - center.z| <= half_height is a convex polygon (maybe a
// point or a segment); it touches the cylinder iff its xy projection comes within `radius` of the axis.
bool TriangleTouchesVerticalCylinder(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& center, double radius,
                                     double half_height) {
  Polygon3 triangle;
  triangle.Add(a);
  triangle.Add(b);
  triangle.Add(c);
  const Polygon3 slab =
      ClipToHalfSpace(ClipToHalfSpace(triangle, center.z() - half_height, 1.0), center.z() + half_height, -1.0);
  if (slab.size == 0) return false;

  // The xy projection, relative to the axis point.
  Polygon2 q;
  for (std::size_t i = 0; i < slab.size; ++i) q.Add(Vec2(slab[i].x() - center.x(), slab[i].y() - center.y()));
  if (ConvexContainsOrigin(q)) return true;
  for (std::size_t i = 0; i < q.size; ++i) {
    if (DistanceToSegment2(Vec2::Zero(), q[i], q.Next(i)) <= radius) return true;
  }
  return false;
}

}  // namespace si
