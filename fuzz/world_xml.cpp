// libFuzzer target: CARIC <s>.world SDF XML (si::ParseCaricWorld). Errors are expected; crashes, UB, leaks and hangs
// are findings.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "scenario/caric/world_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  (void)si::ParseCaricWorld(bytes, "fuzz.world");
  return 0;
}
