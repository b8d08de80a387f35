#pragma once
// The peer strategies' messages (frontier, frontier-plus, racer-plus). The simulator moves them as
// opaque payloads (sim/messages.h); each type gives its name and its encoded size on the wire here.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/math.h"

namespace si::peers::msg {

// "Where I am", sent with every map update.
struct PositionReport {
  static constexpr const char* kTypeName = "peers.position";
  Vec3 position_m = Vec3::Zero();
  Vec3 velocity_mps = Vec3::Zero();
  double yaw_rad = 0.0;
  [[nodiscard]] std::size_t EncodedSizeBytes() const { return 3 * 4 + 3 * 4 + 4; }  // float32 fields
};

// A vehicle's own new map knowledge since its last update to the recipient: voxel indices of the
// frontier map grid (every vehicle derives the same grid from the boxes) that became free or occupied.
struct FrontierMapDelta {
  static constexpr const char* kTypeName = "peers.map_delta";
  std::vector<std::array<std::int16_t, 3>> free_voxels;
  std::vector<std::array<std::int16_t, 3>> occupied_voxels;
  // Two counts (uint32) and three int16 per voxel.
  [[nodiscard]] std::size_t EncodedSizeBytes() const {
    return 4 + 4 + (free_voxels.size() + occupied_voxels.size()) * 3 * 2;
  }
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
  static constexpr const char* kTypeName = "peers.cell_ownership";
  std::vector<CellClaim> claims;
  [[nodiscard]] std::size_t EncodedSizeBytes() const { return 4 + claims.size() * (4 + 4 + 2 + 2); }
};

}  // namespace si::peers::msg
