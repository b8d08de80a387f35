#include "scenario/builtin/solids.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "core/check.h"

namespace si::builtin {
namespace {

// A base ring may deviate this much from its plane (rounding of rotated coordinates).
constexpr double kPlanarityTolerance_m = 1e-6;
// Interest points closer than this to another solid are hidden in a joint or contact.
constexpr double kJointClearance_m = 0.02;
// Samples keep this distance from the edges of their face: a point on an edge has no single normal.
constexpr double kFaceMargin_m = 0.05;
// Points facing down (normal z below -cos 60°) less than this above the ground cannot be
// photographed: no camera gets under them.
constexpr double kGroundClearance_m = 1.0;
constexpr double kDownwardNormalZ = -0.5;

Vec3 VertexCentroid(const std::vector<Vec3>& ring) {
  Vec3 sum = Vec3::Zero();
  for (const auto& v : ring) sum += v;
  return sum / static_cast<double>(ring.size());
}

// Newell's method: the ring's area-weighted normal, oriented by its winding.
Vec3 NewellNormal(const std::vector<Vec3>& ring) {
  Vec3 n = Vec3::Zero();
  for (std::size_t i = 0; i < ring.size(); ++i) n += ring[i].cross(ring[(i + 1) % ring.size()]);
  return n;
}

Face MakeFace(std::vector<int> corners, const std::vector<Vec3>& vertices) {
  const Vec3& a = vertices[static_cast<std::size_t>(corners[0])];
  const Vec3& b = vertices[static_cast<std::size_t>(corners[1])];
  const Vec3& c = vertices[static_cast<std::size_t>(corners[2])];
  Face face;
  face.normal_W = (b - a).cross(c - a).normalized();
  face.offset_m = face.normal_W.dot(a);
  face.corners = std::move(corners);
  return face;
}

// Grid points of one convex face, kept margin_m inside its edges.
void SampleFace(const std::vector<Vec3>& vertices, const Face& face, double spacing_m, double margin_m,
                std::vector<SurfaceSample>& out) {
  // Face frame: u along the first edge, w = n x u; the polygon is counter-clockwise in (u, w).
  const Vec3& origin = vertices[static_cast<std::size_t>(face.corners[0])];
  const Vec3 u = (vertices[static_cast<std::size_t>(face.corners[1])] - origin).normalized();
  const Vec3 w = face.normal_W.cross(u);
  std::vector<Eigen::Vector2d> polygon;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (int corner : face.corners) {
    const Vec3 d = vertices[static_cast<std::size_t>(corner)] - origin;
    polygon.emplace_back(d.dot(u), d.dot(w));
    lo = lo.cwiseMin(polygon.back());
    hi = hi.cwiseMax(polygon.back());
  }
  const auto inside = [&](const Eigen::Vector2d& q) {
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Eigen::Vector2d edge = polygon[(i + 1) % polygon.size()] - polygon[i];
      const Eigen::Vector2d rel = q - polygon[i];
      if ((edge.x() * rel.y() - edge.y() * rel.x()) / edge.norm() < margin_m) return false;
    }
    return true;
  };
  // Cell centres: the face's extent cut into equal cells as close to spacing_m as can be (at least
  // one), so that a face narrower than a cell still carries its centre line and no point sits on an
  // end of a member, where joints hide it.
  const Eigen::Vector2d extent = hi - lo;
  const auto cells = [&](double length) { return std::max(1L, std::lround(length / spacing_m)); };
  const long columns = cells(extent.x());
  const long rows = cells(extent.y());
  const Eigen::Vector2d step(extent.x() / static_cast<double>(columns), extent.y() / static_cast<double>(rows));
  for (long r = 0; r < rows; ++r) {
    for (long c = 0; c < columns; ++c) {
      const Eigen::Vector2d q =
          lo + step.cwiseProduct(Eigen::Vector2d(static_cast<double>(c) + 0.5, static_cast<double>(r) + 0.5));
      if (inside(q)) out.push_back({origin + q.x() * u + q.y() * w, face.normal_W});
    }
  }
}

// Which parts may hide a point: a uniform grid over the parts' bounds, each cell listing the parts
// whose bounds, grown by twice the joint clearance (once for Contains's tolerance, once as slack for
// rounding), meet the cell. A point then tests only the parts of its cell, so that a structure of many
// parts samples in time linear in its points rather than in points times parts. The answer is that of
// testing every part: a part that contains a point within the clearance is listed in its cell.
class PartGrid {
 public:
  explicit PartGrid(std::span<const Part> parts) {
    const double grow_m = 2.0 * kJointClearance_m;
    Aabb all;
    for (const auto& part : parts) {
      all.Extend(part.solid.bounds().min_m);
      all.Extend(part.solid.bounds().max_m);
    }
    if (all.Empty()) return;
    origin_m_ = all.min_m.array() - grow_m;
    const Vec3 extent_m = (all.max_m - all.min_m).array() + 2.0 * grow_m;
    cell_m_ = std::max(extent_m.maxCoeff() / kCellsPerSide, kMinCell_m);
    for (int k = 0; k < 3; ++k) dims_[k] = static_cast<int>(std::floor(extent_m[k] / cell_m_)) + 1;
    cells_.resize(static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2]);
    for (std::size_t j = 0; j < parts.size(); ++j) {
      const Aabb& b = parts[j].solid.bounds();
      const std::array<int, 3> lo = Cell(b.min_m.array() - grow_m);
      const std::array<int, 3> hi = Cell(b.max_m.array() + grow_m);
      for (int x = lo[0]; x <= hi[0]; ++x) {
        for (int y = lo[1]; y <= hi[1]; ++y) {
          for (int z = lo[2]; z <= hi[2]; ++z) cells_[Index({x, y, z})].push_back(j);
        }
      }
    }
  }

  // The parts that may contain p within the clearance; empty outside the grid.
  [[nodiscard]] std::span<const std::size_t> Candidates(const Vec3& p) const {
    if (cells_.empty()) return {};
    const Vec3 u = (p - origin_m_) / cell_m_;
    for (int k = 0; k < 3; ++k) {
      if (!(u[k] >= 0.0) || u[k] >= dims_[k]) return {};
    }
    return cells_[Index(Cell(p))];
  }

 private:
  static constexpr double kCellsPerSide = 48.0;
  static constexpr double kMinCell_m = 0.25;

  // The cell holding p, clamped into the grid.
  [[nodiscard]] std::array<int, 3> Cell(const Vec3& p) const {
    std::array<int, 3> c{};
    for (int k = 0; k < 3; ++k) {
      const double u = std::floor((p[k] - origin_m_[k]) / cell_m_);
      c[k] = static_cast<int>(std::clamp(u, 0.0, static_cast<double>(dims_[k] - 1)));
    }
    return c;
  }
  [[nodiscard]] std::size_t Index(const std::array<int, 3>& c) const {
    return (static_cast<std::size_t>(c[2]) * dims_[1] + c[1]) * dims_[0] + c[0];
  }

  Vec3 origin_m_ = Vec3::Zero();
  double cell_m_ = 1.0;
  std::array<int, 3> dims_{0, 0, 0};
  std::vector<std::vector<std::size_t>> cells_;
};

bool HiddenByOtherPart(const Vec3& p, std::size_t own, std::span<const Part> parts, const PartGrid& grid) {
  const std::span<const std::size_t> candidates = grid.Candidates(p);
  return std::any_of(candidates.begin(), candidates.end(),
                     [&](std::size_t j) { return j != own && parts[j].solid.Contains(p, kJointClearance_m); });
}

bool InsideAnyBox(const Vec3& p, std::span<const OrientedBox> boxes) {
  return std::any_of(boxes.begin(), boxes.end(), [&](const OrientedBox& box) { return box.Contains(p); });
}

// Cast to float and back; the normal is renormalised in float so that it stays a unit vector there.
InterestPoint RoundedToFloat(std::uint32_t id, const SurfaceSample& sample) {
  const Vec3f normal = sample.normal_W.cast<float>().normalized();
  return {id, sample.position_m.cast<float>().cast<double>(), normal.cast<double>()};
}

}  // namespace

Frustum::Frustum(std::vector<Vec3> base_m, const Vec3& offset_m, double top_scale) {
  SI_CHECK(base_m.size() >= 3, "a base ring needs at least three vertices");
  SI_CHECK(std::isfinite(top_scale) && top_scale > 0.0, "top_scale must be > 0");
  Vec3 axis = NewellNormal(base_m);
  SI_CHECK(axis.norm() > 0.0, "the base ring is degenerate");
  axis.normalize();
  // Wind the base counter-clockwise about the direction towards the top ring.
  if (axis.dot(offset_m) < 0.0) {
    std::reverse(base_m.begin(), base_m.end());
    axis = -axis;
  }
  SI_CHECK(axis.dot(offset_m) > 0.0, "the top ring must leave the base plane");
  const Vec3 centre = VertexCentroid(base_m);
  const std::size_t n = base_m.size();
  for (std::size_t i = 0; i < n; ++i) {
    SI_CHECK(std::abs(axis.dot(base_m[i] - centre)) <= kPlanarityTolerance_m, "the base ring is not planar");
    const Vec3 e0 = base_m[(i + 1) % n] - base_m[i];
    const Vec3 e1 = base_m[(i + 2) % n] - base_m[(i + 1) % n];
    SI_CHECK(axis.dot(e0.cross(e1)) > 0.0, "the base ring is not strictly convex");
  }

  vertices_ = base_m;
  for (const auto& b : base_m) vertices_.push_back(centre + offset_m + top_scale * (b - centre));
  for (const auto& v : vertices_) bounds_.Extend(v);

  const int k = static_cast<int>(n);
  std::vector<int> bottom;
  std::vector<int> top;
  for (int i = 0; i < k; ++i) {
    bottom.push_back(k - 1 - i);  // reversed: counter-clockwise seen from below
    top.push_back(k + i);
  }
  faces_.push_back(MakeFace(std::move(bottom), vertices_));
  faces_.push_back(MakeFace(std::move(top), vertices_));
  for (int i = 0; i < k; ++i) {
    const int next = (i + 1) % k;
    faces_.push_back(MakeFace({i, next, k + next, k + i}, vertices_));
  }
}

Frustum Frustum::Cuboid(const Vec3& center_m, const Vec3& size_m, const Mat3& R_world_box) {
  const Vec3 h = 0.5 * size_m;
  std::vector<Vec3> base;
  for (const auto& [sx, sy] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
    base.push_back(center_m + R_world_box * Vec3(sx * h.x(), sy * h.y(), -h.z()));
  }
  return Frustum(std::move(base), R_world_box * Vec3(0.0, 0.0, size_m.z()));
}

Frustum Frustum::Beam(const Vec3& from_m, const Vec3& to_m, double width_m, double depth_m, const Vec3& width_axis) {
  const Vec3 along = (to_m - from_m).normalized();
  const Vec3 across = (width_axis - width_axis.dot(along) * along).normalized();
  SI_CHECK(across.allFinite(), "the width axis must not be parallel to the beam");
  const Vec3 third = along.cross(across);
  std::vector<Vec3> base;
  for (const auto& [sw, sd] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
    base.push_back(from_m + 0.5 * sw * width_m * across + 0.5 * sd * depth_m * third);
  }
  return Frustum(std::move(base), to_m - from_m);
}

bool Frustum::Contains(const Vec3& p_W, double tolerance_m) const {
  if ((p_W.array() < bounds_.min_m.array() - tolerance_m).any() ||
      (p_W.array() > bounds_.max_m.array() + tolerance_m).any()) {
    return false;
  }
  return std::all_of(faces_.begin(), faces_.end(),
                     [&](const Face& f) { return f.normal_W.dot(p_W) - f.offset_m <= tolerance_m; });
}

void Frustum::AppendTo(TriangleMesh& mesh) const {
  const auto first = static_cast<std::uint32_t>(mesh.vertices_m.size());
  for (const auto& v : vertices_) mesh.vertices_m.push_back(v.cast<float>());
  for (const auto& face : faces_) {
    const auto index = [&](std::size_t i) { return first + static_cast<std::uint32_t>(face.corners[i]); };
    for (std::size_t i = 1; i + 1 < face.corners.size(); ++i)
      mesh.triangles.push_back({index(0), index(i), index(i + 1)});
  }
}

std::vector<SurfaceSample> Frustum::SampleFaces(double spacing_m, double margin_m) const {
  SI_CHECK(spacing_m > 0.0, "the sample spacing must be > 0");
  std::vector<SurfaceSample> samples;
  for (const auto& face : faces_) SampleFace(vertices_, face, spacing_m, margin_m, samples);
  return samples;
}

Frustum CuboidIn(const Vec3& origin_m, const Mat3& R_world_local, Span x, Span y, Span z) {
  SI_CHECK(x.hi_m > x.lo_m && y.hi_m > y.lo_m && z.hi_m > z.lo_m, "a cuboid needs spans of positive length");
  const Vec3 centre(0.5 * (x.lo_m + x.hi_m), 0.5 * (y.lo_m + y.hi_m), 0.5 * (z.lo_m + z.hi_m));
  const Vec3 size(x.hi_m - x.lo_m, y.hi_m - y.lo_m, z.hi_m - z.lo_m);
  return Frustum::Cuboid(origin_m + R_world_local * centre, size, R_world_local);
}

std::vector<Vec3> RegularPolygon(const Vec3& center_m, const Vec3& axis, const Vec3& flat_direction, double radius_m,
                                 int sides) {
  SI_CHECK(sides >= 3, "a polygon needs at least three sides");
  const Vec3 a = axis.normalized();
  const Vec3 u = (flat_direction - flat_direction.dot(a) * a).normalized();
  const Vec3 v = a.cross(u);
  std::vector<Vec3> ring;
  const double step = 2.0 * kPi / static_cast<double>(sides);
  for (int i = 0; i < sides; ++i) {
    const double angle = (static_cast<double>(i) + 0.5) * step;
    ring.push_back(center_m + radius_m * (std::cos(angle) * u + std::sin(angle) * v));
  }
  return ring;
}

Structure AssembleStructure(std::span<const Part> parts, std::span<const OrientedBox> boxes, double spacing_m) {
  Structure structure;
  for (const auto& part : parts) part.solid.AppendTo(structure.mesh);
  const PartGrid grid(parts);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (!parts[i].inspectable) continue;
    for (const auto& sample : parts[i].solid.SampleFaces(spacing_m, kFaceMargin_m)) {
      const Vec3& p = sample.position_m;
      if (sample.normal_W.z() < kDownwardNormalZ && p.z() < kGroundClearance_m) continue;
      if (!InsideAnyBox(p, boxes) || HiddenByOtherPart(p, i, parts, grid)) continue;
      const auto id = static_cast<std::uint32_t>(structure.interest_points.size());
      structure.interest_points.push_back(RoundedToFloat(id, sample));
    }
  }
  return structure;
}

void AppendGroundQuad(TriangleMesh& mesh, double x_min_m, double y_min_m, double x_max_m, double y_max_m) {
  const Vec3 a(x_min_m, y_min_m, 0.0);
  const Vec3 b(x_max_m, y_min_m, 0.0);
  const Vec3 c(x_max_m, y_max_m, 0.0);
  const Vec3 d(x_min_m, y_max_m, 0.0);
  mesh.AddTriangle(a, b, c);
  mesh.AddTriangle(a, c, d);
}

OrientedBox EnclosingBox(std::span<const Part> parts, const Mat3& R_world_box, double margin_m) {
  Aabb extent;  // in the box frame
  for (const auto& part : parts) {
    for (const auto& v : part.solid.vertices()) extent.Extend(R_world_box.transpose() * v);
  }
  SI_CHECK(!extent.Empty(), "a box needs at least one part");
  OrientedBox box;
  box.R_world_box = R_world_box;
  box.center_m = R_world_box * (0.5 * (extent.min_m + extent.max_m));
  box.size_m = (extent.max_m - extent.min_m).array() + 2.0 * margin_m;
  return box;
}

VehicleSpawn GroundSpawn(const std::string& name, Role role, double x_m, double y_m) {
  return VehicleSpawn{name, role, Vec3(x_m, y_m, kSpawnHeight_m), 0.0};
}

Vec3 GroundStation(double x_m, double y_m) { return {x_m, y_m, kSpawnHeight_m}; }

ScenarioSpec BuiltinSpec(const std::string& name, double time_limit_s, double r_des_mm_per_px) {
  ScenarioSpec spec;
  spec.name = name;
  spec.source = "builtin";
  spec.time_limit_s = time_limit_s;
  spec.r_des_mm_per_px = r_des_mm_per_px;
  return spec;
}

}  // namespace si::builtin
