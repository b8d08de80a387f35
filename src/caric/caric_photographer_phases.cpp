// The photographer's phase handlers and its part of the protocol (docs/caric-rules.md §16.5,
// §16.7): it trails its explorer, waits in the entry column, inspects the region it is commanded
// to, reports it done, and obeys the explorer's next-box and home commands.
#include <algorithm>
#include <cstdint>
#include <string>

#include "caric/caric_motion.h"
#include "caric/caric_phases.h"
#include "caric/caric_protocol.h"
#include "caric/caric_transitions.h"

namespace si::caric {
namespace {

constexpr double kDoneRepeat_s = 1.0;  // "done" goes out this often while waiting for the next command

}  // namespace

void PhotographerTransfer(CaricVehicle& v, const PhaseTick& tick, sim::PlannerOutput& /*out*/) {
  const HeardVehicle* leader = v.Leader();
  if (leader == nullptr) return;
  const double gap = (leader->position_m - v.position_m).norm();
  // Each follower one voxel further back than the previous one, so that they do not bunch up.
  const int follow_voxels = v.config.follow_distance_voxels + static_cast<int>(v.member_index);
  const double follow_m = follow_voxels * v.config.map.voxel_size_m;
  if (gap < follow_m || v.map_acknowledged == 0) {
    if (!v.motion.path.empty()) v.motion.hold_m = v.position_m;
    v.motion.ClearPath();
    return;
  }
  // At most one plan per replan period, moving or not: a leader just beyond the follow distance
  // gives a path that the follow distance cuts to nothing, and the follower waits.
  if (v.now_s - v.motion.last_plan_s < (tick.idle ? v.config.replan_period_s : 1.0)) return;
  if (PlanTo(v, leader->position_m, map::kGlobalMapId, v.config.transfer_max_expansions, {v.team->team.leader})) {
    // Stop short of the leader.
    const auto behind = static_cast<std::size_t>(follow_voxels);
    const std::size_t keep = v.motion.path.size() > behind ? v.motion.path.size() - behind : 0;
    v.motion.path.resize(keep);
    v.motion.path_voxels.resize(keep);
  }
}

void PhotographerWait(CaricVehicle& v, const PhaseTick& tick, sim::PlannerOutput& out) {
  if (v.phase == CaricPhase::kWaitTeam && v.now_s - v.last_done_sent_s >= kDoneRepeat_s) {
    v.last_done_sent_s = v.now_s;
    out.outbox.push_back(
        sim::Message{"", v.team->team.leader, msg::StatusFlag{kFlagRegionDone, static_cast<std::int64_t>(v.box)}});
  }
  if (tick.idle && v.has_entry && v.now_s - v.motion.last_plan_s > 2.0) {
    const map::VoxelMap& sm = v.maps->map(v.BoxMap());
    const map::VoxelIndex target = EntryColumnTarget(v, v.BoxMap(), v.position_m);
    if (sm.IndexOf(v.position_m) != target)
      PlanTo(v, sm.CenterOf(target), v.BoxMap(), v.config.transfer_max_expansions, {});
    v.motion.last_plan_s = v.now_s;
  }
}

void PhotographerInspect(CaricVehicle& v, const PhaseTick& tick, sim::PlannerOutput& /*out*/) {
  if (!AdvanceLayerTask(v, tick)) return;
  if (v.SilentSince(v.team->team.leader, -1e18, v.config.leader_lost_after_s)) {
    StartReturnHome(v);  // no one to wait for: what was mapped is done
    return;
  }
  WaitForTeam(v, tick.obs);
}

bool PhotographerLeaderLost(const CaricVehicle& v) {
  const bool waiting =
      v.phase == CaricPhase::kTransfer || v.phase == CaricPhase::kWaitAtEntry || v.phase == CaricPhase::kWaitTeam;
  return waiting &&
         v.SilentSince(v.team->team.leader, std::max(v.phase_since_s, v.wait_began_s), v.config.leader_lost_after_s);
}

void PhotographerOnCommand(CaricVehicle& v, const msg::TeamCommand& c, const sim::Observation& obs) {
  if (v.phase == CaricPhase::kReturnHome || v.phase == CaricPhase::kHome) return;
  switch (c.kind) {
    case msg::TeamCommand::Kind::kFollow:
      break;
    case msg::TeamCommand::Kind::kWaitAtEntry:
      // In transfer a later box too: a photographer that joined late follows to whichever box its
      // explorer is at when it takes it on.
      if (c.box >= v.box && c.box < v.team->boxes.size() && v.phase == CaricPhase::kTransfer) {
        v.box = c.box;
        v.entry_m = c.entry_m;
        v.has_entry = true;
        v.phase = CaricPhase::kWaitAtEntry;
        v.phase_since_s = obs.time_s;
        v.motion.ClearPath();
      }
      break;
    case msg::TeamCommand::Kind::kInspectRegion:
      if ((c.box == v.box && v.phase == CaricPhase::kWaitAtEntry) ||
          (c.box >= v.box && c.box < v.team->boxes.size() && v.phase == CaricPhase::kTransfer)) {
        v.box = c.box;
        v.entry_m = c.entry_m;
        v.has_entry = true;
        v.motion.ClearPath();
        StartRegionWork(v, obs);
        if (c.layer_end > c.layer_begin) {
          v.task.layers =
              StrideLayers(v.maps->submap(v.task.map_id), c.layer_begin, c.layer_end, v.config.layer_stride, v.config);
        }
      }
      break;
    case msg::TeamCommand::Kind::kNextBox:
      if (c.box > v.box && c.box < v.team->boxes.size()) StartTransfer(v, c.box, obs);
      break;
    case msg::TeamCommand::Kind::kReturnHome:
      StartReturnHome(v);
      break;
  }
}

}  // namespace si::caric
