// libFuzzer target: CARIC run_<s>.launch XML (si::ParseCaricLaunch). Errors are expected; crashes, UB, leaks and hangs
// are findings.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "scenario/caric/launch_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  (void)si::ParseCaricLaunch(bytes, "run_fuzz.launch");
  return 0;
}
