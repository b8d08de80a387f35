#pragma once
// The `caric` strategy's messages (docs/caric-rules.md §16). The simulator moves them as opaque
// payloads (sim/messages.h); each type gives its name and its encoded size on the wire here.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/math.h"

namespace si::caric::msg {

// "Where I am": every vehicle's heartbeat.
struct PositionReport {
  static constexpr const char* kTypeName = "caric.position";
  Vec3 position_m = Vec3::Zero();
  Vec3 velocity_mps = Vec3::Zero();
  double yaw_rad = 0.0;
  [[nodiscard]] std::size_t EncodedSizeBytes() const;
};

// An acknowledgement or a "done" (the codes of caric/caric_protocol.h), with a small argument.
struct StatusFlag {
  static constexpr const char* kTypeName = "caric.flag";
  std::uint32_t code = 0;
  std::int64_t value = 0;
  [[nodiscard]] std::size_t EncodedSizeBytes() const;
};

// Vehicle -> GCS at start: who I am and where I started (team assignment input).
struct RosterReport {
  static constexpr const char* kTypeName = "caric.roster";
  std::uint8_t role = 0;  // 1 explorer, 2 photographer
  Vec3 start_m = Vec3::Zero();
  [[nodiscard]] std::size_t EncodedSizeBytes() const;
};

// Vehicle -> GCS: the RosterReport of vehicle `name`, heard by the sender and not named in the newest
// assignment it holds (caric/caric_relay.h).
struct RosterRelay {
  static constexpr const char* kTypeName = "caric.roster_relay";
  std::string name;
  RosterReport report;
  [[nodiscard]] std::size_t EncodedSizeBytes() const;
};

// GCS -> everyone: the teams and their task areas is caric::TaskAssignment (task_area.h).

// Explorer -> a follower: map::MapUpdate (map/map_update.h), everything of its log the follower has
// not acknowledged, in one message; the follower applies it whole and acknowledges it with a
// map::MapUpdateAck, or not at all when a section names a submap it does not have yet.

// Every vehicle, 10 Hz: the centres of the voxel it is in and of the one it goes to next (collision
// avoidance).
struct MotionIntent {
  static constexpr const char* kTypeName = "caric.intent";
  Vec3 current_m = Vec3::Zero();
  Vec3 next_m = Vec3::Zero();
  [[nodiscard]] std::size_t EncodedSizeBytes() const;
};

// Explorer -> a follower (or the whole team): what to do next.
struct TeamCommand {
  static constexpr const char* kTypeName = "caric.command";
  enum class Kind : std::uint8_t { kFollow, kWaitAtEntry, kInspectRegion, kNextBox, kReturnHome };
  Kind kind = Kind::kFollow;
  std::uint32_t box = 0;         // index into the team's boxes
  std::int32_t layer_begin = 0;  // the region's layers [begin, end) of that box's submap
  std::int32_t layer_end = 0;
  Vec3 entry_m = Vec3::Zero();  // where to enter the region
  [[nodiscard]] std::size_t EncodedSizeBytes() const;
};

// A follower -> its explorer: "I have your command" (its kind and box name it).
struct CommandAck {
  static constexpr const char* kTypeName = "caric.command_ack";
  TeamCommand::Kind kind = TeamCommand::Kind::kFollow;
  std::uint32_t box = 0;
  [[nodiscard]] static CommandAck Of(const TeamCommand& command) { return {command.kind, command.box}; }
  [[nodiscard]] bool Acknowledges(const TeamCommand& command) const {
    return kind == command.kind && box == command.box;
  }
  [[nodiscard]] std::size_t EncodedSizeBytes() const;
};

}  // namespace si::caric::msg
