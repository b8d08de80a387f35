#pragma once
// Who yields when two vehicles get in each other's way (docs/caric-rules.md §16.7). The paper
// assigns "obstacle avoidance priorities ... based on their roles and the alphabetical order of
// their names" without saying which role comes first. Here explorers outrank photographers:
//  - only explorers sense, so every photographer's work waits on its explorer's mapping; holding the
//    explorer up holds up the whole team;
//  - in transfer mode the photographers follow their explorer, and a follower that yields never
//    blocks the leader it trails;
//  - photographers spend long stretches waiting in the entry column, where yielding costs them nothing.
// Within a role the name decides, in byte-wise order (alphabetical for CARIC's lower-case names).
//
// Over vehicles with distinct names this is a strict total order: exactly one of HasPriority(a, b) and
// HasPriority(b, a) holds, and it is transitive. So the relation "waits for" can never form a cycle:
// in any group the top-ranked vehicle waits for nobody, and once it has passed the next one is top.
// Intended use: every vehicle plans around the others' current and next voxels (temporary obstacles);
// when two block each other, the one without priority gives way (waits or steps aside) and the other
// keeps its plan.

#include <string>

namespace si::search {

enum class VehicleRole { kExplorer, kPhotographer };

struct VehicleRank {
  VehicleRole role = VehicleRole::kExplorer;
  std::string name;
};

// True when `a` has priority over `b`, i.e. b yields to a. False for a vehicle and itself.
inline bool HasPriority(const VehicleRank& a, const VehicleRank& b) {
  if (a.role != b.role) return a.role == VehicleRole::kExplorer;
  return a.name < b.name;
}

}  // namespace si::search
