#pragma once
// Building blocks shared by the built-in scenario generators (towers.cpp, cranes.cpp, hangar.cpp,
// towers_dense.cpp): a convex solid primitive, the assembly of solids and inspection boxes into the
// structure mesh and its interest points, and small helpers for spawns and boxes. Internal to
// src/scenario/builtin.
// All lengths are metres in the world frame W (z up, ground at z = 0).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/math.h"
#include "scenario/scenario.h"
#include "world/interest_point.h"
#include "world/mesh.h"
#include "world/oriented_box.h"

namespace si::builtin {

// A planar convex face of a solid: corners index the solid's vertices, counter-clockwise seen from
// outside; the plane is normal_W · p = offset_m.
struct Face {
  std::vector<int> corners;
  Vec3 normal_W = Vec3::UnitZ();  // outward unit normal
  double offset_m = 0.0;
};

// A point on a solid's surface with the outward unit normal of its face.
struct SurfaceSample {
  Vec3 position_m = Vec3::Zero();
  Vec3 normal_W = Vec3::UnitZ();
};

// A convex solid bounded by two rings: a convex planar polygon `base` and its copy scaled by
// `top_scale` about the base's vertex centroid and moved by `offset_m`. The rings lie in parallel
// planes, so every side face is a planar trapezoid. This covers cuboids, beams between two points,
// prisms, polygonal cylinders, truncated cones (tapered, possibly skewed, like a tail cone) and
// tapered wings. Malformed input (non-planar or non-convex base, offset in the base plane,
// top_scale <= 0) is a programmer error (SI_CHECK).
class Frustum {
 public:
  Frustum(std::vector<Vec3> base_m, const Vec3& offset_m, double top_scale = 1.0);

  // A cuboid of full side lengths size_m, its axes the columns of R_world_box.
  static Frustum Cuboid(const Vec3& center_m, const Vec3& size_m, const Mat3& R_world_box = Mat3::Identity());
  // A straight beam of rectangular section from from_m to to_m: width_m along width_axis (made
  // perpendicular to the beam), depth_m along the third axis. The end faces lie at from_m and to_m.
  static Frustum Beam(const Vec3& from_m, const Vec3& to_m, double width_m, double depth_m, const Vec3& width_axis);

  // The base ring first, then the top ring, vertex i of one above vertex i of the other.
  [[nodiscard]] const std::vector<Vec3>& vertices() const { return vertices_; }
  // Base, top, then one side face per base edge.
  [[nodiscard]] const std::vector<Face>& faces() const { return faces_; }
  [[nodiscard]] const Aabb& bounds() const { return bounds_; }

  // True if p lies inside the solid or within tolerance_m of every face plane (the solid grown by
  // tolerance_m; this includes every point within tolerance_m of it).
  [[nodiscard]] bool Contains(const Vec3& p_W, double tolerance_m) const;

  // Appends the faces as triangles wound counter-clockwise seen from outside (outward normals by the
  // right-hand rule). The solid's vertices are shared by its faces.
  void AppendTo(TriangleMesh& mesh) const;

  // Points of a regular grid on each face: the centres of equal cells, each side as close to
  // spacing_m as divides the face's extent (rows along the face's first edge), kept at least
  // margin_m inside the face's edges. Faces in order, rows then columns within a face.
  [[nodiscard]] std::vector<SurfaceSample> SampleFaces(double spacing_m, double margin_m) const;

 private:
  std::vector<Vec3> vertices_;
  std::vector<Face> faces_;
  Aabb bounds_;
};

// A closed interval [lo_m, hi_m] along one axis of a local frame.
struct Span {
  double lo_m;
  double hi_m;
};

// The cuboid x × y × z of a local frame with origin origin_m and axes the columns of R_world_local
// (a rotation). Empty or inverted spans are a programmer error (SI_CHECK).
Frustum CuboidIn(const Vec3& origin_m, const Mat3& R_world_local, Span x, Span y, Span z);

// A regular polygon of `sides` vertices on a circle of radius_m around center_m, in the plane normal
// to `axis`, counter-clockwise about `axis`. The vertices sit half a step off `flat_direction` (made
// perpendicular to the axis), so that a flat side faces that direction.
std::vector<Vec3> RegularPolygon(const Vec3& center_m, const Vec3& axis, const Vec3& flat_direction, double radius_m,
                                 int sides);

// One solid of a structure. Non-inspectable solids (buildings around the target, foundations,
// landing gear) are in the mesh and hide points but carry none.
struct Part {
  Frustum solid;
  bool inspectable = true;
};

struct Structure {
  TriangleMesh mesh;
  std::vector<InterestPoint> interest_points;
};

// The mesh of all parts (in order) and the interest points: every inspectable part's faces sampled
// at spacing_m, minus the samples hidden in or at another part (within 2 cm: joints and contacts),
// outside every box, or facing down within 1 m of the ground (no camera gets under them). Ids run
// 0..N-1 in part, face, grid order. Positions and normals are rounded to float precision (normal
// renormalised in float) so that float file formats load them back identically.
Structure AssembleStructure(std::span<const Part> parts, std::span<const OrientedBox> boxes, double spacing_m);

// Appends a ground surface at z = 0 over [min_xy, max_xy] (two triangles, normal +z), as the CARIC
// mbs mesh carries one. Ray casts and lidar see it; the collision check treats it as ground.
void AppendGroundQuad(TriangleMesh& mesh, double x_min_m, double y_min_m, double x_max_m, double y_max_m);

// The box with axes R_world_box that holds every vertex of `parts`, grown by margin_m on every side.
OrientedBox EnclosingBox(std::span<const Part> parts, const Mat3& R_world_box, double margin_m);

// CARIC spawns rest on the ground: body origin (and GCS position) at z = 0.1, yaw 0.
constexpr double kSpawnHeight_m = 0.1;
VehicleSpawn GroundSpawn(const std::string& name, Role role, double x_m, double y_m);
Vec3 GroundStation(double x_m, double y_m);

// A spec with the name, source "builtin", limits and the default camera, gimbal and vehicle models.
ScenarioSpec BuiltinSpec(const std::string& name, double time_limit_s, double r_des_mm_per_px);

// The generators (towers.cpp, cranes.cpp, hangar.cpp, towers_dense.cpp). point_spacing_m > 0 overrides the scenario's
// default interest-point spacing; 0 keeps it.
ScenarioSpec MakeTowersScenario(double point_spacing_m);
ScenarioSpec MakeCranesScenario(double point_spacing_m);
ScenarioSpec MakeHangarScenario(double point_spacing_m);
ScenarioSpec MakeTowersDenseScenario(double point_spacing_m);
// random_structure.cpp: `random:<seed>`.
ScenarioSpec MakeRandomScenario(std::uint64_t seed, double point_spacing_m);

}  // namespace si::builtin
