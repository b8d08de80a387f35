#pragma once
// An oriented bounding box: centre and full side lengths in metres, rotation R_world_box whose columns
// are the box axes in the world frame.

#include <array>
#include <string>

#include "core/error.h"
#include "core/math.h"

namespace si {

struct OrientedBox {
  Vec3 center_m = Vec3::Zero();
  Vec3 size_m = Vec3::Ones();
  Mat3 R_world_box = Mat3::Identity();

  [[nodiscard]] Vec3 ToBox(const Vec3& p_W) const { return R_world_box.transpose() * (p_W - center_m); }
  [[nodiscard]] Vec3 ToWorld(const Vec3& p_B) const { return R_world_box * p_B + center_m; }
  // True if p is inside the box grown by `margin_m` on every side.
  [[nodiscard]] bool Contains(const Vec3& p_W, double margin_m = 0.0) const;
  [[nodiscard]] double Volume() const { return size_m.prod(); }
  [[nodiscard]] double Yaw() const { return YawOf(R_world_box); }
  [[nodiscard]] std::array<Vec3, 8> Corners() const;

  // Finite centre, sizes > 0, R a rotation. `source` names the box in the error.
  [[nodiscard]] Status Validate(const std::string& source) const;

  bool operator==(const OrientedBox& other) const = default;
};

}  // namespace si
