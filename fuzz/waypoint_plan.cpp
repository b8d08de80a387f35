// libFuzzer target: the waypoints planner's plan YAML (si::planners::ParseWaypointPlan). Errors are expected; crashes, UB, leaks and hangs are
// findings.
#include "planners/waypoints.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  (void)si::planners::ParseWaypointPlan(std::string(bytes), "plan.yaml");
  return 0;
}
