// The site measures of site_measures.h. Ground triangles are those whose three vertices lie within
// 5 cm of z = 0 (as the collision check's OverlapOptions marks them): the ground quad a built-in or
// the CARIC mbs mesh carries is no structure.

#include "scenario/site_measures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "world/ray_caster.h"

namespace si {
namespace {

constexpr double kGroundTolerance_m = 0.05;
constexpr double kSurfaceFloor_m = 0.3;  // surface below this height is not counted
constexpr double kSurfaceCell_m = 1.0;   // triangles are cut into cells of about this edge
constexpr double kHiddenReach_m = 30.0;  // a face is hidden if structure lies this close ahead
constexpr double kHiddenStart_m = 0.05;  // the ray starts this far off the face
constexpr double kSightRaise_m = 0.2;    // segments start this high above spawns and the GCS

bool IsGround(const TriangleMesh& mesh, std::uint32_t t) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(mesh.Vertex(t, k).z()) > kGroundTolerance_m) return false;
  }
  return true;
}

bool InFootprint(const OrientedBox& box, const Vec3& p) {
  const Vec3 q = box.ToBox(Vec3(p.x(), p.y(), box.center_m.z()));
  return std::abs(q.x()) <= 0.5 * box.size_m.x() && std::abs(q.y()) <= 0.5 * box.size_m.y();
}

bool InAnyBox(std::span<const OrientedBox> boxes, const Vec3& p) {
  return std::any_of(boxes.begin(), boxes.end(), [&](const OrientedBox& b) { return b.Contains(p); });
}

// The triangle is cut into n² equal cells (n from its longest edge); a cell counts where its centroid
// lies: above the floor, and inside a box or not. Adds to total and outside (areas in m²).
void AddSurface(const Vec3& a, const Vec3& b, const Vec3& c, std::span<const OrientedBox> boxes, double& total,
                double& outside) {
  const double area = 0.5 * (b - a).cross(c - a).norm();
  const double edge = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  const int n = std::clamp(static_cast<int>(std::ceil(edge / kSurfaceCell_m)), 1, 64);
  const double cell = area / (n * n);
  const Vec3 u = (b - a) / n;
  const Vec3 v = (c - a) / n;
  const auto count = [&](const Vec3& p) {
    if (p.z() <= kSurfaceFloor_m) return;
    total += cell;
    if (!InAnyBox(boxes, p)) outside += cell;
  };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; i + j < n; ++j) {
      count(a + (i + 1.0 / 3.0) * u + (j + 1.0 / 3.0) * v);
      if (i + j < n - 1) count(a + (i + 2.0 / 3.0) * u + (j + 2.0 / 3.0) * v);
    }
  }
}

double SurfaceOutsideShare(const Scenario& s) {
  const TriangleMesh& mesh = s.mesh();
  double total = 0.0;
  double outside = 0.0;
  for (std::uint32_t t = 0; t < mesh.TriangleCount(); ++t) {
    if (IsGround(mesh, t)) continue;
    AddSurface(mesh.Vertex(t, 0), mesh.Vertex(t, 1), mesh.Vertex(t, 2), s.boxes(), total, outside);
  }
  return total > 0.0 ? outside / total : 0.0;
}

double HiddenShare(const Scenario& s, const RayCaster& caster) {
  const auto& points = s.interest_points();
  if (points.empty()) return 0.0;
  std::vector<Ray> rays;
  rays.reserve(points.size());
  for (const auto& p : points) {
    rays.push_back(Ray{p.position_m + kHiddenStart_m * p.normal_W, p.normal_W, kHiddenReach_m});
  }
  std::vector<RayHit> hits(rays.size());
  caster.FirstHits(rays, hits);
  const auto hidden = std::count_if(hits.begin(), hits.end(),
                                    [&](const RayHit& h) { return h.hit && !IsGround(s.mesh(), h.triangle); });
  return static_cast<double>(hidden) / static_cast<double>(points.size());
}

// The segment from p towards the box centre, ended where it enters the box (the structure inside is
// the target, not an obstacle). Empty (nullopt) if p is inside the box.
std::optional<Segment> TowardsBox(const Vec3& p, const OrientedBox& box) {
  if (box.Contains(p)) return std::nullopt;
  const Vec3 from = box.ToBox(p);
  const Vec3 dir = -from;  // towards the centre, t in [0, 1]
  double enter = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double half = 0.5 * box.size_m[k];
    if (std::abs(dir[k]) < 1e-12) continue;
    const double t0 = (-half - from[k]) / dir[k];
    const double t1 = (half - from[k]) / dir[k];
    enter = std::max(enter, std::min(t0, t1));
  }
  return Segment{p, box.ToWorld(from + enter * dir)};
}

bool SightBlocked(const Scenario& s, const RayCaster& caster) {
  const Vec3 raise(0.0, 0.0, kSightRaise_m);
  const Vec3 gcs = s.gcs_position_m() + raise;
  std::vector<Vec3> origins = {gcs};
  for (const auto& v : s.vehicles()) {
    origins.push_back(v.position_m + raise);
    if (caster.Occluded(Segment{v.position_m + raise, gcs})) return true;
  }
  for (const Vec3& o : origins) {
    for (const auto& box : s.boxes()) {
      const auto segment = TowardsBox(o, box);
      if (segment && caster.Occluded(*segment)) return true;
    }
  }
  return false;
}

double CentreDistance(const Scenario& s) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const auto& box : s.boxes()) {
    for (const Vec3& c : box.Corners()) {
      lo = lo.cwiseMin(c.head<2>());
      hi = hi.cwiseMax(c.head<2>());
    }
  }
  return s.boxes().empty() ? 0.0 : (0.5 * (lo + hi)).norm();
}

}  // namespace

bool BoxesOverlap(const OrientedBox& a, const OrientedBox& b, double margin_m) {
  std::vector<Vec3> axes;
  for (int i = 0; i < 3; ++i) axes.push_back(a.R_world_box.col(i));
  for (int i = 0; i < 3; ++i) axes.push_back(b.R_world_box.col(i));
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const Vec3 c = a.R_world_box.col(i).cross(b.R_world_box.col(j));
      if (c.norm() > 1e-9) axes.push_back(c.normalized());
    }
  }
  const Vec3 d = b.center_m - a.center_m;
  const auto radius = [](const OrientedBox& box, const Vec3& axis) {
    double r = 0.0;
    for (int i = 0; i < 3; ++i) r += 0.5 * box.size_m[i] * std::abs(box.R_world_box.col(i).dot(axis));
    return r;
  };
  return std::all_of(axes.begin(), axes.end(), [&](const Vec3& axis) {
    return radius(a, axis) + radius(b, axis) - std::abs(d.dot(axis)) > margin_m;
  });
}

SiteMeasures MeasureSite(const Scenario& s) {
  SiteMeasures m;
  const auto& vehicles = s.vehicles();
  m.closest_spawns_m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    for (std::size_t j = i + 1; j < vehicles.size(); ++j) {
      const double d = (vehicles[i].position_m - vehicles[j].position_m).head<2>().norm();
      m.closest_spawns_m = std::min(m.closest_spawns_m, d);
    }
  }
  m.spawns_and_gcs = static_cast<int>(vehicles.size()) + 1;
  std::vector<Vec3> stands = {s.gcs_position_m()};
  for (const auto& v : vehicles) stands.push_back(v.position_m);
  for (const Vec3& p : stands) {
    const bool under =
        std::any_of(s.boxes().begin(), s.boxes().end(), [&](const OrientedBox& b) { return InFootprint(b, p); });
    m.spawns_or_gcs_under_box += under ? 1 : 0;
  }
  const RayCaster caster(s.mesh());
  m.surface_outside_boxes_share = SurfaceOutsideShare(s);
  m.hidden_faces_share = HiddenShare(s, caster);
  m.triangles = s.mesh().TriangleCount();
  double area = 0.0;
  for (const auto& box : s.boxes()) area += box.size_m.x() * box.size_m.y();
  m.box_area_per_s_m2 = area / s.time_limit_s();
  for (std::size_t i = 0; i < s.boxes().size() && !m.boxes_overlap; ++i) {
    for (std::size_t j = i + 1; j < s.boxes().size(); ++j) {
      if (BoxesOverlap(s.boxes()[i], s.boxes()[j])) m.boxes_overlap = true;
    }
  }
  m.centre_distance_m = CentreDistance(s);
  m.line_of_sight_blocked = SightBlocked(s, caster);
  return m;
}

}  // namespace si
