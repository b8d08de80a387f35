// libFuzzer target: the caric strategy config YAML (si::caric::ParseCaricConfig). Errors are expected; crashes, UB,
// leaks and hangs are findings.
#include "caric/caric_config.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  (void)si::caric::ParseCaricConfig(std::string(bytes), "caric.yaml");
  return 0;
}
