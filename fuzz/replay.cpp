// libFuzzer target: the replay file reader (si::sim::ParseReplay). Errors are expected; crashes, UB, leaks and hangs
// are findings.
#include "sim/replay.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  (void)si::sim::ParseReplay(bytes, "mission.replay");
  return 0;
}
