#include "sim/messages.h"

namespace si::sim {
namespace {

constexpr std::size_t kStringLengthBytes = 2;
constexpr std::size_t kTypeTagBytes = 1;

std::size_t PayloadSize(const PositionReport&) { return 3 * 4 + 3 * 4 + 4; }  // float32 fields
std::size_t PayloadSize(const StatusFlag&) { return 4 + 8; }

}  // namespace

std::size_t EncodedSize(const Message& message) {
  const std::size_t header =
      kStringLengthBytes + message.from.size() + kStringLengthBytes + message.to.size() + kTypeTagBytes;
  return header + std::visit([](const auto& p) { return PayloadSize(p); }, message.payload);
}

}  // namespace si::sim
