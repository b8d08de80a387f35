// libFuzzer target: the coverage strategy config YAML (si::coverage::ParseCoverageConfig). Errors are expected; crashes, UB,
// leaks and hangs are findings.
#include "coverage/coverage_config.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  (void)si::coverage::ParseCoverageConfig(std::string(bytes), "coverage.yaml");
  return 0;
}
