// libFuzzer target: CARIC box_description.yaml (si::ParseCaricBoxes). Errors are expected; crashes, UB, leaks and hangs
// are findings.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "scenario/caric/box_description.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  (void)si::ParseCaricBoxes(bytes, "box_description.yaml");
  return 0;
}
