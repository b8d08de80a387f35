#pragma once
// A surface point to photograph: position on the structure, outward unit normal, stable id.

#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/math.h"

namespace si {

struct InterestPoint {
  std::uint32_t id = 0;
  Vec3 position_m = Vec3::Zero();
  Vec3 normal_W = Vec3::UnitZ();

  bool operator==(const InterestPoint& other) const = default;
};

// Finite positions, unit normals (|n| within 1e-3 of 1), unique ids. `source` names the set.
Status ValidateInterestPoints(const std::vector<InterestPoint>& points, const std::string& source);

}  // namespace si
