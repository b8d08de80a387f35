#pragma once
// Path costs as integers inside the searches: sums and comparisons are then exact, so that equal-cost
// alternatives tie exactly and the documented tie-breaks decide, not floating-point rounding.

#include <cmath>
#include <cstdint>

namespace si::search::detail {

using FixedCost = std::int64_t;

// 2^20 units per config cost unit: sqrt(2) and sqrt(3) are off by < 5e-7 per step, and with costs up
// to 1e6 (AStarConfig::Validate) a path of 8e6 steps still fits in 63 bits.
inline constexpr double kFixedCostScale = 1048576.0;

inline FixedCost ToFixedCost(double cost) { return static_cast<FixedCost>(std::llround(cost * kFixedCostScale)); }

}  // namespace si::search::detail
