#pragma once
// An indexed triangle mesh in the world frame (metres). Vertices are single precision, as in STL
// files and in Embree's buffers.

#include <array>
#include <cstdint>
#include <vector>

#include "core/error.h"
#include "core/math.h"

namespace si {

struct Aabb {
  Vec3 min_m = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max_m = Vec3::Constant(-std::numeric_limits<double>::infinity());
  [[nodiscard]] bool Empty() const { return (max_m.array() < min_m.array()).any(); }
  void Extend(const Vec3& p) {
    min_m = min_m.cwiseMin(p);
    max_m = max_m.cwiseMax(p);
  }
};

struct TriangleMesh {
  std::vector<Vec3f> vertices_m;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  [[nodiscard]] std::size_t TriangleCount() const { return triangles.size(); }
  [[nodiscard]] Aabb Bounds() const;
  [[nodiscard]] Vec3 Vertex(std::uint32_t triangle, int corner) const {
    return vertices_m[triangles[triangle][static_cast<std::size_t>(corner)]].cast<double>();
  }

  // Appends another mesh (its indices shifted): several meshes merged into one scene.
  void Append(const TriangleMesh& other);

  // Adds a triangle from three world points (vertices are not shared).
  void AddTriangle(const Vec3& a, const Vec3& b, const Vec3& c);
  // Adds the 12 triangles of the axis-aligned box [lo, hi], wound outward.
  void AddAxisAlignedBox(const Vec3& lo, const Vec3& hi);

  // p -> R * (scale .* p) + t, applied to every vertex.
  [[nodiscard]] TriangleMesh Transformed(const Mat3& R, const Vec3& t, const Vec3& scale = Vec3::Ones()) const;

  // Every vertex finite, every index in range. `source` names the mesh in the error.
  [[nodiscard]] Status Validate(const std::string& source) const;

  bool operator==(const TriangleMesh& other) const = default;
};

}  // namespace si
