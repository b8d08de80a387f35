#include "strategy/caric_phases.h"

namespace si::strategy {

const std::array<PhaseRow, kCaricPhaseCount>& CaricPhaseTable() {
  using P = CaricPhase;
  static constexpr std::array<PhaseRow, kCaricPhaseCount> kTable = {{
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
  return kTable;
}

}  // namespace si::strategy
