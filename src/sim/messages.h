#pragma once
// Messages between nodes are typed values (a std::variant), never strings. Each has an encoded size in
// bytes, counted per sender so that communication cost can be reported. Strategies add their payload
// types to `Payload`.

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "core/math.h"

namespace si::sim {

// "Where I am": the basic heartbeat every strategy may send.
struct PositionReport {
  Vec3 position_m = Vec3::Zero();
  Vec3 velocity_mps = Vec3::Zero();
  double yaw_rad = 0.0;
};

// A free-form status flag (e.g. "done"), with a small integer argument.
struct StatusFlag {
  std::uint32_t code = 0;
  std::int64_t value = 0;
};

using Payload = std::variant<PositionReport, StatusFlag>;

constexpr const char* kBroadcast = "";  // `to` of a message for every node in direct line of sight

struct Message {
  std::string from;
  std::string to;  // a node name, or kBroadcast
  Payload payload;
};

// Bytes of the message on a wire: header (sender, recipient, type) plus the payload's fields.
std::size_t EncodedSize(const Message& message);

}  // namespace si::sim
