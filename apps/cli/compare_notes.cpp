#include "compare_notes.h"

#include <fmt/format.h>

namespace si::cli {

std::string PointsLine(const Comparison& c) {
  return fmt::format("only by A: {}, only by B: {}, by both: {} (of {:.0f} interest points)", c.only_a, c.only_b,
                     c.detected_by_both, c.max_score);
}

}  // namespace si::cli
