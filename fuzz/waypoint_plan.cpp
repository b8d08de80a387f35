// libFuzzer target: the waypoints planner's plan YAML (si::strategies::ParseWaypointPlan). Errors are expected;
// crashes, UB, leaks and hangs are findings.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "strategies/waypoints.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  (void)si::strategies::ParseWaypointPlan(std::string(bytes), "plan.yaml");
  return 0;
}
