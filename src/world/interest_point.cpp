#include "world/interest_point.h"

#include <cmath>
#include <unordered_set>

namespace si {

Status ValidateInterestPoints(const std::vector<InterestPoint>& points, const std::string& source) {
  std::unordered_set<std::uint32_t> ids;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    const std::string where = source + ": interest point " + std::to_string(i);
    if (!p.position_m.allFinite()) return Error{where + ": position is not finite"};
    if (!p.normal_W.allFinite()) return Error{where + ": normal is not finite"};
    const double norm = p.normal_W.norm();
    if (std::abs(norm - 1.0) > 1e-3) {
      return Error{where + ": normal has length " + std::to_string(norm) + ", expected a unit vector"};
    }
    if (!ids.insert(p.id).second) return Error{where + ": duplicate id " + std::to_string(p.id)};
  }
  return Ok{};
}

}  // namespace si
