#pragma once
// Where an explorer takes its lidar next once its mapping loops are flown and its views done: the
// frontiers of its map near the boxes (flyable voxels with space nobody has seen two voxels away),
// between towers, under decks, in the gaps loops flown outside never look into. A breadth-first search
// through flyable space from the explorer finds the nearest ones; the best is the one that would show
// the most unseen space near the boxes per metre flown, away from the places already probed.

#include <cstddef>
#include <optional>
#include <span>

#include "core/math.h"
#include "coverage/coverage_map.h"

namespace si::coverage {

struct ProbeSearch {
  std::size_t max_voxels = 60000;    // the search stops after visiting this many flyable voxels
  std::size_t max_candidates = 200;  // ... or after finding this many frontier voxels
  int gain_radius_voxels = 3;        // unseen voxels are counted in this cube around a frontier voxel
  int min_gain_voxels = 8;           // a frontier showing fewer unseen voxels than this is not worth it
  double visited_radius_m = 4.0;     // frontier voxels this close to an earlier probe are skipped
};

struct ProbeGoal {
  Vec3 position_m = Vec3::Zero();
  int gain_voxels = 0;  // unseen voxels near a box around it
  double path_m = 0.0;  // the search's path length to it
};

// The next probe from `from_m` on `map`, or none (no frontier worth it within reach).
[[nodiscard]] std::optional<ProbeGoal> NextProbeGoal(const CoverageMap& map, const Vec3& from_m,
                                                     std::span<const Vec3> probed_m, const ProbeSearch& search);

}  // namespace si::coverage
