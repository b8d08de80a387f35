#include "caric/caric_phases.h"

#include "sim/phase_table.h"

namespace si::caric {
namespace {

using P = CaricPhase;

constexpr std::array<PhaseRow, kCaricPhaseCount> kTable = {{
    {P::kWaitAssignment, "wait assignment", nullptr, nullptr},
    {P::kTransfer, "transfer", ExplorerTransfer, PhotographerTransfer},
    {P::kWaitAtEntry, "wait at entry", nullptr, PhotographerWait},
    {P::kExploreRegion, "explore region", ExplorerExploreRegion, nullptr},
    {P::kDeliverCommand, "deliver cmd", ExplorerDeliverCommand, nullptr},
    {P::kInspect, "inspect", ExplorerInspect, PhotographerInspect},
    {P::kWaitTeam, "wait team", ExplorerWaitTeam, PhotographerWait},
    {P::kReturnHome, "return home", StepReturnHome, StepReturnHome},
    {P::kHome, "home", nullptr, nullptr},
}};

// Row i is phase i: the planner indexes the table by phase.
static_assert(sim::RowsInPhaseOrder(kTable), "kTable's row i must be phase i");

}  // namespace

const std::array<PhaseRow, kCaricPhaseCount>& CaricPhaseTable() { return kTable; }

}  // namespace si::caric
