// libFuzzer target: CARIC interest points PCD (si::ParseInterestPointsPcd). Errors are expected; crashes, UB, leaks and
// hangs are findings.
#include "scenario/pcd.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  (void)si::ParseInterestPointsPcd(bytes, "fuzz.pcd");
  return 0;
}
