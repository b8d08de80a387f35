#include "coverage/coverage_phases.h"

#include "sim/phase_table.h"

namespace si::coverage {
namespace {

using P = CoveragePhase;

constexpr std::array<PhaseRow, kCoveragePhaseCount> kTable = {{
    {P::kStart, "start", nullptr, nullptr},
    {P::kWait, "wait", nullptr, PhotographerWait},
    {P::kTakeoff, "takeoff", ExplorerTakeoff, PhotographerTakeoff},
    {P::kMap, "map", ExplorerMap, nullptr},
    {P::kPlan, "plan", ExplorerPlan, nullptr},
    {P::kDeliver, "deliver", ExplorerDeliver, nullptr},
    {P::kTour, "tour", ExplorerTour, StepTour},
    {P::kHome, "home", StepHome, StepHome},
    {P::kIdle, "idle", StepIdle, StepIdle},
    {P::kUpload, "upload", StepUpload, StepUpload},
    {P::kFollow, "follow", StepFollow, StepFollow},
    {P::kProbe, "probe", ExplorerProbe, nullptr},
}};

// Row i is phase i: the planner indexes the table by phase.
static_assert(sim::RowsInPhaseOrder(kTable), "kTable's row i must be phase i");

}  // namespace

const std::array<PhaseRow, kCoveragePhaseCount>& CoveragePhaseTable() { return kTable; }

}  // namespace si::coverage
