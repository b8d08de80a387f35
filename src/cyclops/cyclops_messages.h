#pragma once
// The messages of `cyclops`. The simulator moves them as opaque payloads (sim/messages.h).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/math.h"
#include "cyclops/lattice.h"

namespace si::cyclops::msg {

// "Where I am", 5 Hz: who is in sight (a broadcast reaches only those), for the overlay and the split.
struct Position {
  static constexpr const char* kTypeName = "cyclops.position";
  Vec3 position_m = Vec3::Zero();
  [[nodiscard]] std::size_t EncodedSizeBytes() const { return 3 * 4; }  // float32
};

// The GCS's lattice (origin, size in cells, edge) and its own position, 1 Hz.
struct Lattice {
  static constexpr const char* kTypeName = "cyclops.lattice";
  LatticeDef def;
  Vec3 gcs_position_m = Vec3::Zero();
  [[nodiscard]] std::size_t EncodedSizeBytes() const { return 3 * 4 + 3 * 2 + 4 + 3 * 4; }
};

// An explorer's blocked cells (or the GCS relaying the newest one it heard), on the sender's lattice.
struct BlockedList {
  static constexpr const char* kTypeName = "cyclops.blocked";
  LatticeDef def;
  bool from_explorer = true;  // false: relayed by the GCS
  std::vector<std::uint32_t> cells;
  std::vector<std::uint32_t> seen_cells;  // ours (unseen_blocks): cells a lidar ray crossed
  // The lattice (22 bytes), the flag, two counts, then 2 bytes per cell (4 on a lattice of more than
  // 65,536 cells).
  [[nodiscard]] std::size_t EncodedSizeBytes() const {
    return 22 + 1 + 4 + 4 + (cells.size() + seen_cells.size()) * (def.Count() > 65536 ? 4 : 2);
  }
};

}  // namespace si::cyclops::msg
