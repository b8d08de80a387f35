#pragma once
// Fleet notation `aEbP`: a explorers and b photographers. They are taken from the scenario's spawns in
// file order, by role; more than the scenario has are generated (named explorer3, photographer4, ...)
// and placed on a row near the GCS, 3 m apart.

#include <string>
#include <vector>

#include "core/error.h"
#include "scenario/scenario.h"

namespace si::sim {

struct FleetSize {
  int explorers = 0;
  int photographers = 0;
};

// "2E3P" -> {2, 3}. At least one vehicle, at most 16 of each role.
Expected<FleetSize> ParseFleet(const std::string& text);
std::string FleetName(const FleetSize& fleet);
FleetSize FleetOf(const Scenario& scenario);

// The spawns of the mission: explorers first, then photographers.
std::vector<VehicleSpawn> SelectFleet(const Scenario& scenario, const FleetSize& fleet);

}  // namespace si::sim
