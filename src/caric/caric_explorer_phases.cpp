// The explorer's phase handlers (docs/caric-rules.md §16.4, §16.5, §16.7): it picks and reaches
// each box's entry voxel, maps the bottom layer of every photographer region and delivers the
// command to inspect it, inspects its own region (and those of lost photographers), waits for the
// team's "done", and leads the team on to the next box or home.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "caric/caric_motion.h"
#include "caric/caric_phases.h"
#include "caric/caric_transitions.h"
#include "search/spiral.h"

namespace si::caric {
namespace {

using map::VoxelIndex;
using map::VoxelMap;

constexpr double kWaitTeamRetry_s = 30.0;  // nobody heard for this long: back to the entry voxel
constexpr int kColumnRetryEvery = 4;       // undelivered command: back to the waiting column every 4th retry

msg::TeamCommand CommandFor(msg::TeamCommand::Kind kind, std::size_t box) {
  msg::TeamCommand c;
  c.kind = kind;
  c.box = static_cast<std::uint32_t>(box);
  return c;
}

// docs/caric-rules.md §16.5: first fly into line of sight of the waiting photographer (the free
// voxel of the waiting column nearest to us); if that fails or does not help, step to the adjacent
// free voxels in turn, retrying the command from each; every few steps try the column again.
void RetryDelivery(CaricVehicle& v, const std::string& member) {
  const std::uint16_t box_map = v.BoxMap();
  const VoxelMap& m = v.maps->map(box_map);
  const int attempt = v.deliver_attempts++;
  v.motion.last_plan_s = v.now_s;
  if (attempt % kColumnRetryEvery == 0) {
    const VoxelIndex target = EntryColumnTarget(v, box_map, v.position_m);
    if (m.IndexOf(v.position_m) != target &&
        PlanTo(v, m.CenterOf(target), box_map, v.config.transfer_max_expansions, {member}))
      return;
  }
  const VoxelIndex here = m.IndexOf(v.position_m);
  const std::vector<VoxelIndex> obstacles = v.Obstacles(m);
  const auto& neighbours = map::AllNeighbours();
  for (std::size_t k = 0; k < neighbours.size(); ++k) {
    // A different neighbour each attempt, in a fixed order.
    const VoxelIndex n = here + neighbours[(static_cast<std::size_t>(attempt) * 7 + k) % neighbours.size()];
    if (!v.Passable(m, n) || m.CenterOf(n).z() < v.config.map.ground_clearance_m + v.config.map.voxel_size_m) continue;
    if (std::find(obstacles.begin(), obstacles.end(), n) != obstacles.end()) continue;
    if (PlanTo(v, m.CenterOf(n), box_map, v.config.transfer_max_expansions, {})) return;
  }
}

// (Re)selects the entry voxel: spiral candidates, layer by layer, the first reachable one.
void SelectEntry(CaricVehicle& v) {
  const VoxelMap& sm = v.maps->map(v.BoxMap());
  const VoxelMap& gm = v.maps->global();
  const search::GridView view = v.View(sm);
  const VoxelIndex me = sm.IndexOf(v.position_m);
  // A stalled transfer (the progress watch fired) searches with the flight home's budget, and from the
  // nearest voxel over all rings (the reference's three rings from a corner found no entry on random:7).
  const search::EntryOrderConfig order = v.transfer_stalls > 0 ? search::EntryOrderConfig{} : v.config.entry_order;
  const int budget = v.transfer_stalls > 0
                         ? std::max(v.config.transfer_max_expansions, v.config.return_home_max_expansions)
                         : v.config.transfer_max_expansions;
  int tries = 0;
  for (int layer = 0, usable = 0; layer < sm.dims().z && usable < v.config.entry_max_layers; ++layer) {
    bool layer_usable = false;
    for (const VoxelIndex& c : search::EntryCandidates(view.bounds, layer, me, order)) {
      if (sm.IsOccupied(c)) continue;
      const Vec3 w = sm.CenterOf(c);
      // Not at ground level (a voxel above the ground voxels at least).
      if (w.z() < v.config.map.ground_clearance_m + v.config.map.voxel_size_m) continue;
      layer_usable = true;
      if (gm.IsOccupied(gm.IndexOf(w))) continue;
      if (++tries > 4) break;
      if (PlanTo(v, w, map::kGlobalMapId, budget, {})) {
        v.entry_m = w;
        v.has_entry = true;
        return;
      }
    }
    if (layer_usable) ++usable;
    if (tries > 4) break;
  }
}

// On to the next region: the current one's photographer has its command, or is lost.
void NextRegion(CaricVehicle& v, const sim::Observation& obs) {
  ++v.region;
  v.motion.ClearPath();
  StartRegionWork(v, obs);
}

}  // namespace

void ExplorerTransfer(CaricVehicle& v, const PhaseTick& tick, sim::PlannerOutput& /*out*/) {
  const VoxelMap& sm = v.maps->map(v.BoxMap());
  const VoxelMap& gm = v.maps->global();
  if (v.has_entry && (v.position_m - v.entry_m).norm() < v.config.map.voxel_size_m) {
    for (const std::string& member : v.team->team.photographers) {
      msg::TeamCommand c = CommandFor(msg::TeamCommand::Kind::kWaitAtEntry, v.box);
      c.entry_m = v.entry_m;
      v.ledger.Command(member, c);
    }
    v.motion.ClearPath();
    StartRegionWork(v, tick.obs);
    return;
  }
  // Progress watch: no metre nearer the entry for transfer_stall_s (held by others, or a path that
  // leads nowhere): drop the entry and the path and select again.
  if (v.has_entry && (v.position_m - v.entry_m).norm() < v.transfer_best_m - 1.0) {
    v.transfer_best_m = (v.position_m - v.entry_m).norm();
    v.transfer_progress_s = v.now_s;
  }
  if (v.now_s - v.transfer_progress_s > v.config.transfer_stall_s) {
    v.transfer_progress_s = v.now_s;
    v.transfer_best_m = 1e18;
    ++v.transfer_stalls;
    v.has_entry = false;
    v.motion.ClearPath();
    v.motion.last_plan_s = -1e9;
  }
  const bool entry_bad = v.has_entry && (sm.IsOccupied(sm.IndexOf(v.entry_m)) || gm.IsOccupied(gm.IndexOf(v.entry_m)));
  if (v.now_s - v.motion.last_plan_s < v.config.replan_period_s) return;
  if (!tick.idle && !entry_bad && v.now_s - v.motion.last_plan_s < 2.0) return;
  v.motion.last_plan_s = v.now_s;
  SelectEntry(v);
}

void ExplorerExploreRegion(CaricVehicle& v, const PhaseTick& tick, sim::PlannerOutput& /*out*/) {
  if (!AdvanceLayerTask(v, tick)) return;
  msg::TeamCommand c = CommandFor(msg::TeamCommand::Kind::kInspectRegion, v.box);
  const map::LayerRange region = TeamRegions(v, v.BoxMap())[v.region];
  c.layer_begin = region.begin;
  c.layer_end = region.end;
  c.entry_m = v.entry_m;
  v.ledger.Command(v.team->team.photographers[v.region], c);
  v.phase = CaricPhase::kDeliverCommand;
  v.phase_since_s = tick.obs.time_s;
  v.deliver_attempts = 0;
  v.motion.last_plan_s = v.now_s;  // first wait a retry period where we are: the photographer may hear us
}

void ExplorerDeliverCommand(CaricVehicle& v, const PhaseTick& tick, sim::PlannerOutput& /*out*/) {
  const std::string& member = v.team->team.photographers[v.region];
  // Given up on and not heard since the command went out: lost (or out of reach for good).
  if (v.now_s - v.phase_since_s > v.config.command_give_up_s &&
      v.SilentSince(member, v.phase_since_s, v.config.command_give_up_s))
    v.ledger.MarkLost(member);
  if (v.ledger.Lost(member)) {
    v.ledger.Withdraw(member);
    v.ledger.MarkTakenOver(member, v.box);
    v.ledger.QueueRegion(TeamRegions(v, v.BoxMap())[v.region]);
    NextRegion(v, tick.obs);
    return;
  }
  // Never wait forever on one command: after the give-up time the explorer goes on with the next
  // region; the command stays pending and goes out whenever the photographer is heard again.
  if (!v.ledger.Pending(member) || v.now_s - v.phase_since_s > v.config.command_give_up_s) {
    NextRegion(v, tick.obs);
    return;
  }
  if (!tick.idle || v.now_s - v.motion.last_plan_s < v.config.command_retry_period_s) return;
  RetryDelivery(v, member);
}

void ExplorerInspect(CaricVehicle& v, const PhaseTick& tick, sim::PlannerOutput& /*out*/) {
  if (!AdvanceLayerTask(v, tick)) return;
  if (const std::optional<map::LayerRange> region = v.ledger.PopQueuedRegion()) {
    StartInspecting(v, v.BoxMap(), *region);
    return;
  }
  WaitForTeam(v, tick.obs);
}

void ExplorerWaitTeam(CaricVehicle& v, const PhaseTick& tick, sim::PlannerOutput& /*out*/) {
  const std::vector<std::string>& photographers = v.team->team.photographers;
  if (v.moving_on) {
    // The team's next-box (or home) command must reach every photographer before the explorer
    // leaves: out of sight it would never hear it. Retry as for a region command, then give up.
    std::string undelivered;
    for (const std::string& member : photographers) {
      if (v.ledger.Pending(member) && !v.ledger.Lost(member)) undelivered = member;
    }
    if (undelivered.empty() || v.now_s - v.phase_since_s > v.config.command_give_up_s) {
      v.moving_on = false;
      if (v.box + 1 >= v.team->boxes.size()) {
        StartReturnHome(v);
      } else {
        StartTransfer(v, v.box + 1, tick.obs);
      }
      return;
    }
    if (tick.idle && v.now_s - v.motion.last_plan_s >= v.config.command_retry_period_s) RetryDelivery(v, undelivered);
    return;
  }
  bool all = true;
  for (const std::string& member : photographers) {
    if (v.SilentSince(member, v.wait_began_s, v.config.teammate_lost_after_s)) v.ledger.MarkLost(member);
    if (v.ledger.Lost(member)) continue;
    if (v.ledger.Pending(member) || !v.ledger.Done(member, v.box)) all = false;
  }
  // A photographer lost after it was commanded: its region of this box is the explorer's now.
  for (std::size_t index = 0; index < photographers.size(); ++index) {
    const std::string& member = photographers[index];
    if (!v.ledger.Lost(member) || v.ledger.Done(member, v.box) || v.ledger.TakenOver(member, v.box)) continue;
    v.ledger.MarkTakenOver(member, v.box);
    StartInspecting(v, v.BoxMap(), TeamRegions(v, v.BoxMap())[index]);
    return;
  }
  if (all) {
    const bool last = v.box + 1 >= v.team->boxes.size();
    for (const std::string& member : photographers) {
      v.ledger.Command(member, last ? CommandFor(msg::TeamCommand::Kind::kReturnHome, v.box)
                                    : CommandFor(msg::TeamCommand::Kind::kNextBox, v.box + 1));
    }
    v.moving_on = true;
    v.phase_since_s = v.now_s;
    v.deliver_attempts = 0;
    v.motion.last_plan_s = v.now_s;
    return;
  }
  if (tick.idle && v.now_s - v.phase_since_s > kWaitTeamRetry_s) {
    // Nobody heard: go to the entry voxel, in line of sight of the entry column.
    v.phase_since_s = v.now_s;
    PlanTo(v, v.entry_m, v.BoxMap(), v.config.transfer_max_expansions, {});
  }
}

}  // namespace si::caric
