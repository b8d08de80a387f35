#include "caric/team_assignment.h"

#include <set>

#include "core/check.h"

namespace si::caric {
namespace {

// Wire layout shared with the simulator's messages (sim/messages.cpp): strings and list lengths are
// prefixed by a 16-bit count.
constexpr std::size_t kCountBytes = 2;

std::size_t StringBytes(const std::string& s) { return kCountBytes + s.size(); }

}  // namespace

TeamAssignment AssignTeams(const std::vector<RosterVehicle>& roster) {
  std::set<std::string_view> names;
  for (const RosterVehicle& vehicle : roster) {
    SI_CHECK(names.insert(vehicle.name).second, "duplicate vehicle name in the roster: " + vehicle.name);
  }

  TeamAssignment assignment;
  std::vector<Vec3> leader_positions_m;
  for (const RosterVehicle& vehicle : roster) {
    if (vehicle.role != Role::kExplorer) continue;
    assignment.teams.push_back(Team{vehicle.name, {}});
    leader_positions_m.push_back(vehicle.start_position_m);
  }

  for (const RosterVehicle& vehicle : roster) {
    if (vehicle.role != Role::kPhotographer) continue;
    if (assignment.teams.empty()) {
      assignment.unassigned.push_back(vehicle.name);
      continue;
    }
    // Squared distances compare like distances, and an exact tie stays exact (no square root), so the
    // strict < keeps the first team on ties as the spec asks.
    std::size_t nearest = 0;
    double nearest_distance_sq_m2 = (leader_positions_m[0] - vehicle.start_position_m).squaredNorm();
    for (std::size_t t = 1; t < leader_positions_m.size(); ++t) {
      const double distance_sq_m2 = (leader_positions_m[t] - vehicle.start_position_m).squaredNorm();
      if (distance_sq_m2 < nearest_distance_sq_m2) {
        nearest = t;
        nearest_distance_sq_m2 = distance_sq_m2;
      }
    }
    assignment.teams[nearest].photographers.push_back(vehicle.name);
  }
  return assignment;
}

std::optional<std::size_t> TeamIndexOf(const TeamAssignment& assignment, std::string_view name) {
  for (std::size_t t = 0; t < assignment.teams.size(); ++t) {
    const Team& team = assignment.teams[t];
    if (team.leader == name) return t;
    for (const std::string& photographer : team.photographers) {
      if (photographer == name) return t;
    }
  }
  return std::nullopt;
}

std::size_t EncodedSizeBytes(const Team& team) {
  std::size_t bytes = StringBytes(team.leader) + kCountBytes;
  for (const std::string& photographer : team.photographers) bytes += StringBytes(photographer);
  return bytes;
}

std::size_t EncodedSizeBytes(const TeamAssignment& assignment) {
  std::size_t bytes = kCountBytes;
  for (const Team& team : assignment.teams) bytes += EncodedSizeBytes(team);
  bytes += kCountBytes;
  for (const std::string& name : assignment.unassigned) bytes += StringBytes(name);
  return bytes;
}

}  // namespace si::caric
