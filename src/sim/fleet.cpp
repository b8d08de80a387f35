#include "sim/fleet.h"

#include <algorithm>
#include <cctype>

namespace si::sim {
namespace {

constexpr int kMaxPerRole = 16;
constexpr double kGeneratedSpacing_m = 3.0;

}  // namespace

Expected<FleetSize> ParseFleet(const std::string& text) {
  // Exactly: 1-2 digits, 'E', 1-2 digits, 'P'.
  const auto bad = [&] {
    return Error{"fleet '" + text + "': expected aEbP, e.g. 2E3P (a explorers, b photographers)"};
  };
  const std::size_t e = text.find('E');
  if (e == std::string::npos || text.size() < 4 || text.back() != 'P') return bad();
  const std::string a = text.substr(0, e);
  const std::string b = text.substr(e + 1, text.size() - e - 2);
  const auto digits = [](const std::string& s) {
    return !s.empty() && s.size() <= 2 &&
           std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
  };
  if (!digits(a) || !digits(b)) return bad();
  FleetSize fleet{std::stoi(a), std::stoi(b)};
  if (fleet.explorers + fleet.photographers == 0) return Error{"fleet '" + text + "': needs at least one vehicle"};
  if (fleet.explorers > kMaxPerRole || fleet.photographers > kMaxPerRole) {
    return Error{"fleet '" + text + "': at most " + std::to_string(kMaxPerRole) + " vehicles of each role"};
  }
  return fleet;
}

std::string FleetName(const FleetSize& fleet) {
  return std::to_string(fleet.explorers) + "E" + std::to_string(fleet.photographers) + "P";
}

FleetSize FleetOf(const Scenario& scenario) {
  FleetSize fleet;
  for (const auto& v : scenario.vehicles()) (v.role == Role::kExplorer ? fleet.explorers : fleet.photographers)++;
  return fleet;
}

std::vector<VehicleSpawn> SelectFleet(const Scenario& scenario, const FleetSize& fleet) {
  std::vector<VehicleSpawn> selected;
  int generated = 0;
  for (const Role role : {Role::kExplorer, Role::kPhotographer}) {
    const int wanted = role == Role::kExplorer ? fleet.explorers : fleet.photographers;
    int taken = 0;
    for (const auto& v : scenario.vehicles()) {
      if (v.role == role && taken < wanted) {
        selected.push_back(v);
        ++taken;
      }
    }
    for (; taken < wanted; ++taken) {
      ++generated;
      VehicleSpawn v;
      v.role = role;
      v.name = std::string(role == Role::kExplorer ? "explorer" : "photographer") + std::to_string(selected.size() + 1);
      // A row behind the GCS (−y side), away from the CARIC spawns which lie at +y and +x of it.
      v.position_m = scenario.gcs_position_m() + Vec3(kGeneratedSpacing_m * generated, -kGeneratedSpacing_m, 0.0);
      v.position_m.z() = 0.1;
      selected.push_back(v);
    }
  }
  return selected;
}

}  // namespace si::sim
