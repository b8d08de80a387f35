#pragma once
// Team assignment, done once by the GCS from the vehicles' reported start positions
// (docs/caric-rules.md §16.1): one team per explorer, the explorer its leader; each photographer
// joins the team whose explorer is nearest to it (Euclidean, at start), ties to the team that comes
// first. Pure function on plain values: the GCS planner calls it on the roster it has heard by
// message.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/math.h"
#include "scenario/scenario.h"

namespace si::caric {

// One vehicle as the GCS knows it: name and role from the roster, start position from its report.
struct RosterVehicle {
  std::string name;
  Role role = Role::kExplorer;
  Vec3 start_position_m = Vec3::Zero();
};

struct Team {
  std::string leader;                      // the explorer
  std::vector<std::string> photographers;  // roster order; the leader is not listed here
  // Number of vehicles in the team: what the task areas are shared in proportion to.
  [[nodiscard]] std::size_t Size() const { return 1 + photographers.size(); }
  bool operator==(const Team& other) const = default;
};

struct TeamAssignment {
  std::vector<Team> teams;  // one per explorer, in the explorers' roster order
  // Photographers without a team. Only non-empty when the roster has no explorer: then no team can be
  // formed, which is a mission outcome (the photographers cannot map anything), not an input error.
  std::vector<std::string> unassigned;
  bool operator==(const TeamAssignment& other) const = default;
};

// Vehicle names must be unique (checked: they are how teams refer to their members).
TeamAssignment AssignTeams(const std::vector<RosterVehicle>& roster);

// The index in `assignment.teams` of the team that `name` leads or belongs to; none if unassigned or
// unknown.
std::optional<std::size_t> TeamIndexOf(const TeamAssignment& assignment, std::string_view name);

// Bytes on a wire (for the message carrying them): names as a 16-bit length + characters, lists as a
// 16-bit count + items, the same layout as the simulator's messages.
std::size_t EncodedSizeBytes(const Team& team);
std::size_t EncodedSizeBytes(const TeamAssignment& assignment);

}  // namespace si::caric
