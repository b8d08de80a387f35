// libFuzzer target: the fault schedule YAML of run --faults (si::sim::ParseFaultSchedule). Errors are expected;
// crashes, UB, leaks and hangs are findings.
#include "sim/faults_yaml.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  (void)si::sim::ParseFaultSchedule(std::string(bytes), "faults.yaml");
  return 0;
}
