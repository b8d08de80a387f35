#include "caric/caric_vehicle_planner.h"

#include <cstdio>
#include <utility>
#include <vector>

#include "caric/caric_motion.h"
#include "caric/caric_phases.h"
#include "caric/caric_protocol.h"
#include "caric/caric_relay.h"
#include "caric/caric_takeoff.h"
#include "caric/caric_transitions.h"
#include "search/priority.h"

namespace si::caric {
namespace {

using map::VoxelIndex;
using map::VoxelMap;

constexpr double kHeardRecently_s = 1.0;  // a node heard this recently is taken to be in line of sight

}  // namespace

CaricVehiclePlanner::CaricVehiclePlanner(const CaricConfig& config, std::string name, sim::NodeRole role)
    : vehicle_(config, std::move(name), role) {
  search::SeparationConfig separation;
  separation.separation_m = config.separation_m > 0 ? config.separation_m : 1.0;
  separation.heard_within_s = kCaricIntentValid_s;
  separation.hold_only_toward = true;
  separation_ = search::SeparationKeeper(separation);
}

void CaricVehiclePlanner::KeepSeparation(sim::PlannerOutput& out) {
  const CaricVehicle& v = vehicle_;
  if (v.config.separation_m <= 0 || !out.setpoint || v.phase == CaricPhase::kWaitAssignment) return;
  // Rank = position in the order of search::HasPriority (explorers, then names): how many outrank it.
  const auto vehicle_rank = [](const std::string& n, sim::NodeRole role) {
    return search::VehicleRank{
        role == sim::NodeRole::kPhotographer ? search::VehicleRole::kPhotographer : search::VehicleRole::kExplorer, n};
  };
  const auto rank_of = [&](const std::string& n) {
    const auto r = v.roles.find(n);
    const search::VehicleRank me = vehicle_rank(n, r != v.roles.end() ? r->second : sim::NodeRole::kExplorer);
    std::size_t rank = 0;
    for (const auto& [other, role] : v.roles) {
      if (role != sim::NodeRole::kGcs && search::HasPriority(vehicle_rank(other, role), me)) ++rank;
    }
    return rank;
  };
  std::vector<search::Neighbour> neighbours;
  for (const auto& [other, o] : v.others) {
    if (v.roles.contains(other)) neighbours.push_back({rank_of(other), o.position_m, o.velocity_mps, o.heard_s});
  }
  const bool velocity_mode = out.setpoint->position_m.norm() < 0.01 && out.setpoint->velocity_mps.norm() > 0.0;
  const Vec3 heading = velocity_mode ? out.setpoint->velocity_mps : Vec3(out.setpoint->position_m - v.position_m);
  // Backing away only where this vehicle's own lidar keeps the map fresh (an explorer's, clear of
  // occupied voxels by one voxel); a photographer's map lags behind its explorer's, and a photographer
  // that backed into a part not mapped yet was lost (random:13): it holds instead.
  const auto flyable = [&](const Vec3& a, const Vec3& b) {
    if (!v.maps || !v.IsExplorer() || v.Blind()) return false;
    const VoxelMap& gm = v.maps->global();
    for (int k = 0; k <= 4; ++k) {
      const VoxelIndex voxel = gm.IndexOf(a + (b - a) * (k / 4.0));
      if (!gm.IsFree(voxel)) return false;
      for (const VoxelIndex& dv : map::AllNeighbours()) {
        if (gm.Contains(voxel + dv) && gm.IsOccupied(voxel + dv)) return false;
      }
    }
    return true;
  };
  const search::SeparationAction action =
      separation_.Decide(v.now_s, v.position_m, heading, rank_of(v.name), neighbours, flyable);
  if (action.kind == search::SeparationAction::Kind::kKeep) {
    separation_hold_m_.reset();
    return;
  }
  const double yaw_rad = out.setpoint->yaw_rad;
  if (action.kind == search::SeparationAction::Kind::kBackAway) {
    separation_hold_m_.reset();
    sim::Setpoint s;
    s.velocity_mps = action.velocity_mps;
    s.yaw_rad = yaw_rad;
    out.setpoint = s;
  } else {
    if (!separation_hold_m_) {
      separation_hold_m_ = v.position_m;
      separation_hold_since_s_ = v.now_s;
    }
    out.setpoint = sim::Setpoint::HoldAt(*separation_hold_m_, yaw_rad);
    if (v.now_s - separation_hold_since_s_ > v.config.separation_hold_max_s) DropHeldGoal();
  }
}

void CaricVehiclePlanner::DropHeldGoal() {
  // Held for separation too long (a vehicle that ranks higher waits where this one must go, random:750):
  // a layer task gives up the voxel it was heading for and picks another; any other flight replans.
  CaricMotionState& motion = vehicle_.motion;
  const bool layer_work = vehicle_.phase == CaricPhase::kInspect || vehicle_.phase == CaricPhase::kExploreRegion;
  if (layer_work && !motion.path_voxels.empty() && vehicle_.maps && motion.path_map != map::kGlobalMapId &&
      motion.path_map < vehicle_.maps->MapCount())
    vehicle_.maps->map(motion.path_map).MarkVisited(motion.path_voxels.back());
  motion.hold_m = vehicle_.position_m;
  motion.ClearPath();
  motion.last_plan_s = vehicle_.now_s - vehicle_.config.replan_period_s;
  separation_hold_since_s_ = vehicle_.now_s;  // a new bound for the next hold
}

void CaricVehiclePlanner::HandleMessage(const sim::Message& msg, const sim::Observation& obs, sim::PlannerOutput& out) {
  CaricVehicle& v = vehicle_;
  if (const auto* a = msg.payload.As<TaskAssignment>()) {
    OnAssignmentHeard(v, msg.from, *a, out);
    OnAssignment(v, *v.latest_assignment, obs);
    return;
  }
  if (const auto* rr = msg.payload.As<msg::RosterReport>()) {
    OnRosterReportHeard(v, msg.from, *rr, out);
    return;
  }
  if (const auto* p = msg.payload.As<msg::PositionReport>()) {
    v.ledger.HeardAgain(msg.from);  // heard again: it was out of sight, not lost
    HeardVehicle& o = v.others[msg.from];
    o.position_m = p->position_m;
    o.velocity_mps = p->velocity_mps;
    o.heard_s = obs.time_s;
    return;
  }
  if (const auto* i = msg.payload.As<msg::MotionIntent>()) {
    HeardVehicle& o = v.others[msg.from];
    o.current_m = i->current_m;
    o.next_m = i->next_m;
    o.has_intent = true;
    o.heard_s = obs.time_s;
    return;
  }
  if (const auto* f = msg.payload.As<msg::StatusFlag>()) {
    if (!v.IsExplorer()) return;
    if (f->code == kFlagRegionDone) v.ledger.ReportDone(msg.from, f->value);
    return;
  }
  if (const auto* ack = msg.payload.As<msg::CommandAck>()) {
    if (v.IsExplorer()) v.ledger.Acknowledge(msg.from, *ack);
    return;
  }
  if (const auto* a = msg.payload.As<map::MapUpdateAck>()) {
    if (v.IsExplorer() && a->through_entry <= share_.LogSize()) share_.Acknowledge(msg.from, a->through_entry);
    return;
  }
  if (const auto* u = msg.payload.As<map::MapUpdate>()) {
    if (v.IsExplorer() || !v.maps || !v.team || msg.from != v.team->team.leader) return;
    // Cumulative from what the follower acknowledged: applied whole, it brings the follower to its end.
    if (u->Apply(*v.maps) && u->begin_entry <= v.map_acknowledged && u->end_entry > v.map_acknowledged) {
      v.map_acknowledged = u->end_entry;
    }
    return;
  }
  if (const auto* c = msg.payload.As<msg::TeamCommand>()) {
    if (v.IsExplorer() || !v.team || msg.from != v.team->team.leader) return;
    out.outbox.push_back(sim::Message{"", msg.from, msg::CommandAck::Of(*c)});
    PhotographerOnCommand(v, *c, obs);
  }
}

void CaricVehiclePlanner::Decide(const sim::Observation& obs, sim::PlannerOutput& out) {
  CaricVehicle& v = vehicle_;
  if (!v.team || !v.maps) return;
  const PhaseTick tick{obs, v.motion.Idle()};

  // Lost teammates (issue 7): an explorer inspects the region of a photographer it cannot reach with a
  // command or stops hearing while it waits (kDeliverCommand, kWaitTeam); a photographer whose explorer
  // stays silent finishes the region it is inspecting (its map stays valid) and flies home. Silence
  // counts only from when the vehicle began to wait: while busy elsewhere it cannot expect to hear.
  if (!v.IsExplorer() && PhotographerLeaderLost(v)) StartReturnHome(v);

  // Leave for home in time (captures count only once they reach the GCS).
  if (v.phase != CaricPhase::kReturnHome && v.phase != CaricPhase::kHome && obs.time_limit_s > 0 &&
      obs.mission_time_s > 0) {
    const double eta_s = 1.5 * (v.position_m - v.home_m).norm() / v.config.cruise_speed_mps;
    if (obs.time_limit_s - obs.mission_time_s < eta_s + v.config.return_home_margin_s) StartReturnHome(v);
  }

  const PhaseRow& row = CaricPhaseTable()[static_cast<std::size_t>(v.phase)];
  const PhaseHandler handler = v.IsExplorer() ? row.explorer : row.photographer;
  if (handler != nullptr) handler(v, tick, out);
}

void CaricVehiclePlanner::Start(const sim::Observation& obs) {
  CaricVehicle& v = vehicle_;
  started_ = true;
  v.start_m = v.position_m;
  v.last_scan_s = v.now_s;
  v.home_m = v.start_m + Vec3(0, 0, v.config.home_height_m);
  v.motion.hold_m = v.home_m;
  v.motion.hold_yaw_rad = v.yaw_rad;
  v.takeoff.wait_began_s = v.now_s;
  if (v.start_m.z() > kTakeoffStartedAirborne_m) v.takeoff.stage = TakeoffStage::kDone;  // in the air already
  if (obs.roster != nullptr) {
    for (const sim::RosterEntry& e : *obs.roster) {
      v.roles[e.name] = e.role;
      v.roster.push_back(e.name);
      if (e.role == sim::NodeRole::kGcs && v.gcs_name.empty()) v.gcs_name = e.name;
    }
  }
}

void CaricVehiclePlanner::MapAndShare(const sim::Observation& obs, sim::PlannerOutput& out) {
  CaricVehicle& v = vehicle_;
  if (!v.maps) return;
  if (!v.IsExplorer()) {
    // A follower is where it is: its voxel of the current box's submap is free.
    if (v.box + 1 < v.maps->MapCount()) {
      VoxelMap& sm = v.maps->map(v.BoxMap());
      const VoxelIndex here = sm.IndexOf(v.position_m);
      if (sm.Contains(here)) sm.MarkSeen(here);
    }
    if (v.team && v.map_acknowledged > 0 && v.now_s - last_share_s_ >= v.config.replan_period_s) {
      last_share_s_ = v.now_s;
      out.outbox.push_back(sim::Message{"", v.team->team.leader, map::MapUpdateAck{v.map_acknowledged}});
    }
    return;
  }
  const std::vector<Vec3> others = v.OtherPositions();
  std::vector<map::MapVoxel> fresh;
  const bool carve = v.config.fly_seen_free_only && v.team && v.BoxMap() < v.maps->MapCount();
  for (const sim::LidarScan& scan : obs.scans) {
    v.maps->InsertScan(scan.points_W_m, v.position_m, others, &fresh);
    // The free space the followers may fly through, in the current box's submap only.
    if (carve) v.maps->CarveScan(scan.points_W_m, scan.origin_W_m, v.BoxMap(), &fresh);
  }
  share_.Record(fresh);
  const auto heard_recently = [&](const std::string& member) {
    const auto it = v.others.find(member);
    return it != v.others.end() && v.now_s - it->second.heard_s <= kHeardRecently_s;
  };
  if (v.team && v.now_s - last_share_s_ >= v.config.replan_period_s) {
    last_share_s_ = v.now_s;
    for (const std::string& member : v.Followers()) {
      if (!heard_recently(member)) continue;
      std::optional<map::MapUpdate> update = share_.MakeUpdate(member);
      if (update) out.outbox.push_back(sim::Message{"", member, std::move(*update)});
    }
  }
  // Unacknowledged commands, every tick to the members heard recently.
  for (const auto& [member, command] : v.ledger.pending()) {
    if (heard_recently(member)) out.outbox.push_back(sim::Message{"", member, command});
  }
}

void CaricVehiclePlanner::Broadcast(const sim::Observation& obs, sim::PlannerOutput& out) {
  CaricVehicle& v = vehicle_;
  if (v.now_s - last_intent_s_ < v.config.intent_period_s - 1e-9) return;
  last_intent_s_ = v.now_s;
  msg::PositionReport report;
  report.position_m = v.position_m;
  report.velocity_mps = obs.state.velocity_mps;
  report.yaw_rad = v.yaw_rad;
  out.outbox.push_back(sim::Message{"", sim::kBroadcast, report});
  if (v.maps) {
    const VoxelMap& gm = v.maps->global();
    msg::MotionIntent intent;
    intent.current_m = gm.CenterOf(gm.IndexOf(v.position_m));
    intent.next_m = v.motion.path.empty() ? intent.current_m : gm.CenterOf(gm.IndexOf(v.motion.path.front()));
    // Climbing its column: the top of the climb is where it goes next.
    if (v.takeoff.stage == TakeoffStage::kClimb) intent.next_m = gm.CenterOf(gm.IndexOf(v.takeoff.target_m));
    out.outbox.push_back(sim::Message{"", sim::kBroadcast, intent});
  }
}

sim::PlannerOutput CaricVehiclePlanner::Tick(const sim::Observation& obs) {
  CaricVehicle& v = vehicle_;
  sim::PlannerOutput out;
  v.now_s = obs.time_s;
  v.position_m = obs.state.position_m;
  v.yaw_rad = obs.state.yaw_rad;
  if (!started_) Start(obs);
  if (!obs.alive) return out;

  if (!obs.scans.empty()) v.last_scan_s = v.now_s;
  for (const sim::Message& m : obs.inbox) HandleMessage(m, obs, out);
  if (!v.team) {
    msg::RosterReport report;
    report.role = v.IsExplorer() ? 1 : 2;
    report.start_m = v.start_m;
    out.outbox.push_back(sim::Message{"", sim::kBroadcast, report});
  }
  RelayReports(v, out);
  // Not named by the assignment for too long: an explorer flies home (a photographer waits on).
  if (!v.team && v.IsExplorer() && v.phase == CaricPhase::kWaitAssignment && v.unnamed_since_s >= 0 &&
      v.now_s - v.unnamed_since_s > v.config.assignment_wait_max_s)
    StartReturnHome(v);
  MapAndShare(obs, out);

  // On the ground or climbing its column the take-off rules keep the distance (caric_takeoff.h).
  if (!StepTakeoff(v, out)) {
    Decide(obs, out);
    MoveAndAim(v, obs, out);
    KeepSeparation(out);
  }
  Broadcast(obs, out);
  out.status = Status();
  return out;
}

std::string CaricVehiclePlanner::Status() const {
  const CaricVehicle& v = vehicle_;
  std::string status = CaricPhaseTable()[static_cast<std::size_t>(v.phase)].name;
  if (v.takeoff.stage == TakeoffStage::kGround && v.takeoff.blocker != nullptr)
    return status + ", on the ground: " + v.takeoff.blocker;
  if (v.takeoff.stage == TakeoffStage::kClimb) return status + ", take-off climb";
  if (v.team && v.phase != CaricPhase::kWaitAssignment && v.phase != CaricPhase::kReturnHome &&
      v.phase != CaricPhase::kHome) {
    status += " box " + std::to_string(v.box + 1) + "/" + std::to_string(v.team->boxes.size());
  }
  if (!v.motion.path.empty()) {
    const Vec3& goal = v.motion.path.back();
    char to[48];
    std::snprintf(to, sizeof to, " to (%.0f, %.0f, %.0f)", goal.x(), goal.y(), goal.z());
    status += to;
  }
  return status;
}

}  // namespace si::caric
