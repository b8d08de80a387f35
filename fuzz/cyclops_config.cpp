// libFuzzer target: the cyclops strategy config YAML (si::cyclops::ParseCyclopsConfig). Errors are expected; crashes, UB, leaks and hangs are
// findings.
#include "cyclops/cyclops_config.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  (void)si::cyclops::ParseCyclopsConfig(std::string(bytes), "cyclops.yaml");
  return 0;
}
