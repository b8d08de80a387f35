#pragma once
// Messages between nodes are typed values (a std::variant), never strings. Each has an encoded size in
// bytes, counted per sender so that communication cost can be reported. Strategies add their payload
// types to `Payload`.

#include <array>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "core/math.h"
#include "world/oriented_box.h"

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

// --- The seed strategy's messages (seed-strategy.md) ---

// Vehicle -> GCS at start: who I am and where I started (team assignment input).
struct RosterReport {
  std::uint8_t role = 0;  // 1 explorer, 2 photographer
  Vec3 start_m = Vec3::Zero();
};

// One box of a team's task area, with where to enter it and where it ends.
struct BoxTask {
  OrientedBox box;
  Vec3 entry_m = Vec3::Zero();
  Vec3 exit_m = Vec3::Zero();
};

struct TeamTask {
  std::string leader;                // the explorer
  std::vector<std::string> members;  // photographers, in roster order
  std::vector<BoxTask> boxes;        // in flying order
};

// GCS -> everyone: the teams and their task areas.
struct TaskAssignment {
  std::vector<TeamTask> teams;
};

// Explorer -> followers: the voxels of one map that became occupied (kind 0) or were seen free (kind 1)
// since the last update. `sequence` is the end of the explorer's log range [begin_entry, sequence) that
// these voxels are part of (map/map_update.h); `map_id` names the map (0 global, i >= 1 the team's
// i-th submap). One message per section of an update; the follower acknowledges `sequence`
// (StatusFlag).
struct MapVoxels {
  std::uint32_t sequence = 0;
  std::uint32_t begin_entry = 0;
  std::uint16_t map_id = 0;
  std::uint8_t kind = 0;
  std::vector<std::array<std::int16_t, 3>> voxels;
};

// Every vehicle, 10 Hz: the centres of the voxel it is in and of the one it goes to next (collision
// avoidance).
struct MotionIntent {
  Vec3 current_m = Vec3::Zero();
  Vec3 next_m = Vec3::Zero();
};

// Explorer -> a follower (or the whole team): what to do next.
struct TeamCommand {
  enum class Kind : std::uint8_t { kFollow, kWaitAtEntry, kInspectRegion, kNextBox, kReturnHome };
  Kind kind = Kind::kFollow;
  std::uint32_t box = 0;         // index into the team's boxes
  std::int32_t layer_begin = 0;  // the region's layers [begin, end) of that box's submap
  std::int32_t layer_end = 0;
  Vec3 entry_m = Vec3::Zero();  // where to enter the region
};

// --- The peer strategies' messages (src/peers) ---

// A vehicle's own new map knowledge since its last update to the recipient: voxel indices of the
// frontier map grid (every vehicle derives the same grid from the boxes) that became free or occupied.
struct FrontierMapDelta {
  std::vector<std::array<std::int16_t, 3>> free_voxels;
  std::vector<std::array<std::int16_t, 3>> occupied_voxels;
};

// RACER-like cell ownership: claims (cell, new owner) with a logical stamp; a receiver keeps, per cell,
// the claim with the larger (stamp, initiator). Sent after a pairwise re-balance and periodically.
struct CellClaim {
  std::uint32_t cell = 0;
  std::uint32_t stamp = 0;
  std::uint16_t owner = 0;      // index among the roster's vehicles
  std::uint16_t initiator = 0;  // the vehicle that made the claim
};
struct CellOwnership {
  std::vector<CellClaim> claims;
};

using Payload = std::variant<PositionReport, StatusFlag, RosterReport, TaskAssignment, MapVoxels, MotionIntent,
                             TeamCommand, FrontierMapDelta, CellOwnership>;

constexpr const char* kBroadcast = "";  // `to` of a message for every node in direct line of sight

struct Message {
  std::string from;
  std::string to;  // a node name, or kBroadcast
  Payload payload;
};

// Bytes of the message on a wire: header (sender, recipient, type) plus the payload's fields.
std::size_t EncodedSize(const Message& message);

}  // namespace si::sim
