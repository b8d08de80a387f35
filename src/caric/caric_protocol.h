#pragma once
// The StatusFlag codes of the `caric` strategy's protocol (sent with msg::StatusFlag, caric/caric_messages.h).

#include <cstdint>

namespace si::caric {

enum CaricFlag : std::uint32_t {
  kFlagAssignmentAck = 1,  // vehicle -> GCS: I have the TaskAssignment
  // 2 was the map acknowledgement, now a map::MapUpdateAck
  // 3 was the command acknowledgement, now a msg::CommandAck
  kFlagRegionDone = 4,  // photographer -> explorer: done with my region of box `value`
};

}  // namespace si::caric
