#include "world/mesh.h"

#include <string>

namespace si {

Aabb TriangleMesh::Bounds() const {
  Aabb box;
  for (const auto& v : vertices_m) box.Extend(v.cast<double>());
  return box;
}

void TriangleMesh::Append(const TriangleMesh& other) {
  const auto offset = static_cast<std::uint32_t>(vertices_m.size());
  vertices_m.insert(vertices_m.end(), other.vertices_m.begin(), other.vertices_m.end());
  triangles.reserve(triangles.size() + other.triangles.size());
  for (const auto& t : other.triangles) triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

void TriangleMesh::AddTriangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const auto first = static_cast<std::uint32_t>(vertices_m.size());
  vertices_m.push_back(a.cast<float>());
  vertices_m.push_back(b.cast<float>());
  vertices_m.push_back(c.cast<float>());
  triangles.push_back({first, first + 1, first + 2});
}

void TriangleMesh::AddAxisAlignedBox(const Vec3& lo, const Vec3& hi) {
  const Vec3 c[8] = {{lo.x(), lo.y(), lo.z()}, {hi.x(), lo.y(), lo.z()}, {hi.x(), hi.y(), lo.z()},
                     {lo.x(), hi.y(), lo.z()}, {lo.x(), lo.y(), hi.z()}, {hi.x(), lo.y(), hi.z()},
                     {hi.x(), hi.y(), hi.z()}, {lo.x(), hi.y(), hi.z()}};
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (const auto& f : faces) {
    AddTriangle(c[f[0]], c[f[1]], c[f[2]]);
    AddTriangle(c[f[0]], c[f[2]], c[f[3]]);
  }
}

TriangleMesh TriangleMesh::Transformed(const Mat3& R, const Vec3& t, const Vec3& scale) const {
  TriangleMesh out = *this;
  for (auto& v : out.vertices_m) v = (R * scale.cwiseProduct(v.cast<double>()) + t).cast<float>();
  return out;
}

Status TriangleMesh::Validate(const std::string& source) const {
  for (std::size_t i = 0; i < vertices_m.size(); ++i) {
    if (!vertices_m[i].allFinite()) return Error{source + ": vertex " + std::to_string(i) + " is not finite"};
  }
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    for (auto index : triangles[i]) {
      if (index >= vertices_m.size()) {
        return Error{source + ": triangle " + std::to_string(i) + " refers to vertex " + std::to_string(index) +
                     " of " + std::to_string(vertices_m.size())};
      }
    }
  }
  return Ok{};
}

}  // namespace si
