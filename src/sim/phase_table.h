#pragma once
// A planner's phase table (caric/caric_phases.h, coverage/coverage_phases.h): one row per phase, in
// phase order, so that the planner indexes it by phase.

#include <array>
#include <cstddef>

namespace si::sim {

// True when row i of `table` is phase i (Row::phase: the phase enum).
template <typename Row, std::size_t N>
constexpr bool RowsInPhaseOrder(const std::array<Row, N>& table) {
  for (std::size_t i = 0; i < N; ++i) {
    if (static_cast<std::size_t>(table[i].phase) != i) return false;
  }
  return true;
}

}  // namespace si::sim
