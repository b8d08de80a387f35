#include "sim/messages.h"

namespace si::sim {
namespace {

constexpr std::size_t kStringLengthBytes = 2;
constexpr std::size_t kTypeTagBytes = 1;

}  // namespace

std::size_t EncodedSize(const Message& message) {
  const std::size_t header =
      kStringLengthBytes + message.from.size() + kStringLengthBytes + message.to.size() + kTypeTagBytes;
  return header + message.payload.size_bytes();
}

}  // namespace si::sim
