// libFuzzer target: the peer strategies' config YAML (si::peers::ParsePeerConfig). Errors are expected; crashes, UB, leaks and hangs are
// findings.
#include "peers/peer_config.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  (void)si::peers::ParsePeerConfig(std::string(bytes), "peer.yaml", si::peers::FrontierPlannerConfig{});
  return 0;
}
