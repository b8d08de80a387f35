// libFuzzer target: the CLI numeric lists --pose, --gimbal, --gimbal-rates (si::ParseNumberList) and the scalar
// parsers. Errors are expected; crashes, UB, leaks and hangs are findings.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/parse.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  (void)si::ParseNumberList(bytes);
  (void)si::ParseFiniteDouble(bytes);
  (void)si::ParseInteger(bytes);
  return 0;
}
