#include "sim/messages.h"

namespace si::sim {
namespace {

constexpr std::size_t kStringLengthBytes = 2;
constexpr std::size_t kTypeTagBytes = 1;

std::size_t PayloadSize(const PositionReport&) { return 3 * 4 + 3 * 4 + 4; }  // float32 fields
std::size_t PayloadSize(const StatusFlag&) { return 4 + 8; }
std::size_t PayloadSize(const RosterReport&) { return 1 + 3 * 4; }
constexpr std::size_t kBoxBytes = (3 + 3 + 9) * 4;  // centre, size, rotation as float32
constexpr std::size_t kBoxTaskBytes = kBoxBytes + 2 * 3 * 4;
std::size_t PayloadSize(const TaskAssignment& a) {
  std::size_t bytes = 2;  // team count
  for (const auto& team : a.teams) {
    bytes += kStringLengthBytes + team.leader.size() + 2 + 2 + team.boxes.size() * kBoxTaskBytes;
    for (const auto& m : team.members) bytes += kStringLengthBytes + m.size();
  }
  return bytes;
}
std::size_t PayloadSize(const MapVoxels& v) { return 4 + 4 + 2 + 1 + 4 + v.voxels.size() * 3 * 2; }
std::size_t PayloadSize(const MotionIntent&) { return 2 * 3 * 4; }
std::size_t PayloadSize(const TeamCommand&) { return 1 + 4 + 4 + 4 + 3 * 4; }
// Two counts (uint32) and three int16 per voxel.
std::size_t PayloadSize(const FrontierMapDelta& d) {
  return 4 + 4 + (d.free_voxels.size() + d.occupied_voxels.size()) * 3 * 2;
}
std::size_t PayloadSize(const CellOwnership& c) { return 4 + c.claims.size() * (4 + 4 + 2 + 2); }

}  // namespace

std::size_t EncodedSize(const Message& message) {
  const std::size_t header =
      kStringLengthBytes + message.from.size() + kStringLengthBytes + message.to.size() + kTypeTagBytes;
  return header + std::visit([](const auto& p) { return PayloadSize(p); }, message.payload);
}

}  // namespace si::sim
