#pragma once
// The `coverage` vehicle's phases and their handlers, one per (phase, role): the table the planner
// dispatches by. Explorer handlers are in coverage_explorer_phases.cpp, photographer ones in
// coverage_photographer_phases.cpp, those both roles share (an explorer that helps another follows it
// as a photographer does) in coverage_shared_phases.cpp.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "coverage/coverage_messages.h"
#include "coverage/coverage_vehicle_state.h"
#include "coverage/mapping_route.h"
#include "sim/planner.h"

namespace si::coverage {

// A phase's work in one tick: flies, moves the mission on.
using PhaseHandler = void (*)(CoverageVehicle& v, const sim::Observation& obs, sim::PlannerOutput& out);

struct PhaseRow {
  CoveragePhase phase;
  const char* name;           // for the replay's status line
  PhaseHandler explorer;      // null: the role never is in this phase, or does nothing in it
  PhaseHandler photographer;  // null: likewise
};

inline constexpr std::size_t kCoveragePhaseCount = static_cast<std::size_t>(CoveragePhase::kProbe) + 1;
// Indexed by phase: row i is phase i.
const std::array<PhaseRow, kCoveragePhaseCount>& CoveragePhaseTable();

// Explorer (coverage_explorer_phases.cpp).
// Appends a loop around each cluster to the mapping route (nearest first) and the clusters to its own.
void AddToRoute(CoverageVehicle& v, const std::vector<BoxCluster>& clusters);
void ExplorerTakeoff(CoverageVehicle& v, const sim::Observation& obs, sim::PlannerOutput& out);
void ExplorerMap(CoverageVehicle& v, const sim::Observation& obs, sim::PlannerOutput& out);
void ExplorerPlan(CoverageVehicle& v, const sim::Observation& obs, sim::PlannerOutput& out);
void ExplorerDeliver(CoverageVehicle& v, const sim::Observation& obs, sim::PlannerOutput& out);
// Once its final plan is out (and it helps nobody): lost teammates' views taken over, and the views
// not yet done shared again now and then; then the tour (StepTour).
void ExplorerTour(CoverageVehicle& v, const sim::Observation& obs, sim::PlannerOutput& out);
// Out of views with time left: to the next frontier of its map (frontier_probe.h), sharing views of
// what it finds as on the tour; back on the tour when it has views again, home when it is time.
void ExplorerProbe(CoverageVehicle& v, const sim::Observation& obs, sim::PlannerOutput& out);

// Photographer (coverage_photographer_phases.cpp).
void PhotographerWait(CoverageVehicle& v, const sim::Observation& obs, sim::PlannerOutput& out);
void PhotographerTakeoff(CoverageVehicle& v, const sim::Observation& obs, sim::PlannerOutput& out);
// Its explorer's tour (a photographer, or an explorer helping another): applied unless it has it
// already, and acknowledged.
void TakeTour(CoverageVehicle& v, const std::string& from, const msg::Tour& t, sim::PlannerOutput& out);

// Both roles (coverage_shared_phases.cpp).
void StepIdle(CoverageVehicle& v, const sim::Observation& obs, sim::PlannerOutput& out);
void StepFollow(CoverageVehicle& v, const sim::Observation& obs, sim::PlannerOutput& out);
void StepTour(CoverageVehicle& v, const sim::Observation& obs, sim::PlannerOutput& out);
void StepUpload(CoverageVehicle& v, const sim::Observation& obs, sim::PlannerOutput& out);
void StepHome(CoverageVehicle& v, const sim::Observation& obs, sim::PlannerOutput& out);

}  // namespace si::coverage
