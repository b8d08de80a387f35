#pragma once
// The `caric` UAV's phases and their handlers, one per (phase, role): the table the planner dispatches
// by. Explorer handlers are in caric_explorer_phases.cpp, photographer ones in
// caric_photographer_phases.cpp, those both roles share in caric_transitions.cpp.

#include <array>

#include "caric/caric_messages.h"
#include "caric/caric_transitions.h"
#include "caric/caric_vehicle_state.h"
#include "sim/planner.h"

namespace si::caric {

// A phase's work in one tick: replans, moves the mission on, may send messages.
using PhaseHandler = void (*)(CaricVehicle& v, const PhaseTick& tick, sim::PlannerOutput& out);

struct PhaseRow {
  CaricPhase phase;
  const char* name;           // for the replay's status line
  PhaseHandler explorer;      // null: the role never is in this phase, or just holds
  PhaseHandler photographer;  // null: likewise
};

inline constexpr std::size_t kCaricPhaseCount = static_cast<std::size_t>(CaricPhase::kHome) + 1;
// Indexed by phase: row i is phase i.
const std::array<PhaseRow, kCaricPhaseCount>& CaricPhaseTable();

// Explorer (caric_explorer_phases.cpp).
void ExplorerTransfer(CaricVehicle& v, const PhaseTick& tick, sim::PlannerOutput& out);
void ExplorerExploreRegion(CaricVehicle& v, const PhaseTick& tick, sim::PlannerOutput& out);
void ExplorerDeliverCommand(CaricVehicle& v, const PhaseTick& tick, sim::PlannerOutput& out);
void ExplorerInspect(CaricVehicle& v, const PhaseTick& tick, sim::PlannerOutput& out);
void ExplorerWaitTeam(CaricVehicle& v, const PhaseTick& tick, sim::PlannerOutput& out);

// Photographer (caric_photographer_phases.cpp).
void PhotographerTransfer(CaricVehicle& v, const PhaseTick& tick, sim::PlannerOutput& out);
// kWaitAtEntry and kWaitTeam: in the entry column; in kWaitTeam it also reports its region done.
void PhotographerWait(CaricVehicle& v, const PhaseTick& tick, sim::PlannerOutput& out);
void PhotographerInspect(CaricVehicle& v, const PhaseTick& tick, sim::PlannerOutput& out);
// True when the photographer waits on (kTransfer, kWaitAtEntry, kWaitTeam) an explorer silent since the
// wait began for longer than leader_lost_after_s: it flies home.
bool PhotographerLeaderLost(const CaricVehicle& v);
// Its explorer's command (already acknowledged).
void PhotographerOnCommand(CaricVehicle& v, const msg::TeamCommand& command, const sim::Observation& obs);

}  // namespace si::caric
