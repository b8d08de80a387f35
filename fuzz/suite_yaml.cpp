// libFuzzer target: a bench suite YAML (si::bench::ParseSuite). Errors are expected; crashes, UB, leaks and hangs are
// findings.
#include "bench/suite.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  (void)si::bench::ParseSuite(std::string(bytes), "suite.yaml");
  return 0;
}
