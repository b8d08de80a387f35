#include "coverage/coverage_planner.h"

#include <algorithm>
#include <optional>
#include <sstream>

#include "coverage/coverage_phases.h"

namespace si::coverage {
namespace {

constexpr double kFrontalMmPerPxPerM = 0.2719;  // docs/caric-rules.md §8.7
constexpr double kBeaconPeriod_s = 0.2;
constexpr double kHeardPointSpacing_m = 3.0;  // places the GCS was heard from, kept this far apart

}  // namespace

sim::PlannerOutput CoverageGcsPlanner::Tick(const sim::Observation& obs) {
  sim::PlannerOutput out;
  out.outbox.push_back(sim::Message{"", sim::kBroadcast, msg::Beacon{obs.state.position_m, Vec3::Zero(), 0}});
  return out;
}

CoveragePlanner::CoveragePlanner(const CoverageConfig& config, std::string name, sim::NodeRole role)
    : vehicle_(config, std::move(name), role) {}

void CoveragePlanner::Start(const sim::Observation& obs) {
  CoverageVehicle& v = vehicle_;
  CoverageTeamLedger& t = v.team;
  v.boxes = obs.boxes != nullptr ? *obs.boxes : std::vector<OrientedBox>{};
  v.map = std::make_unique<CoverageMap>(v.config, v.boxes);
  v.map->RequireSeenEverywhere(!v.IsExplorer() && v.config.photographers_seen_only);
  if (obs.r_des_mm_per_px > 0.0) v.d1_m = obs.r_des_mm_per_px / kFrontalMmPerPxPerM;
  v.start_m = obs.state.position_m;
  std::vector<std::string> explorers;
  std::vector<std::string> photographers;
  if (obs.roster != nullptr) {
    for (std::size_t i = 0; i < obs.roster->size(); ++i) {
      const sim::RosterEntry& e = (*obs.roster)[i];
      if (e.name == v.name) v.roster_index = i;
      if (e.role == sim::NodeRole::kGcs) v.gcs_name = e.name;
      t.roster_index_of[e.name] = i;
      if (e.role == sim::NodeRole::kExplorer) explorers.push_back(e.name);
      if (e.role == sim::NodeRole::kPhotographer) photographers.push_back(e.name);
    }
  }
  v.home_m = v.start_m + Vec3(0, 0, 4.0 + 2.5 * static_cast<double>(v.roster_index > 0 ? v.roster_index - 1 : 0));
  if (explorers.empty()) {
    v.phase = CoveragePhase::kIdle;  // nobody maps: nothing can be flown safely
    return;
  }
  const std::size_t e_count = explorers.size();
  t.explorers = explorers;
  // Each team's share of the boxes is its size (every vehicle knows every team's: where its work is).
  std::vector<double> team_sizes(e_count, 1.0);
  for (std::size_t j = 0; j < photographers.size(); ++j) team_sizes[j % e_count] += 1.0;
  t.shares = ShareBoxes(v.boxes, team_sizes, 2.0 * v.config.orbit_distance_m);
  if (v.IsExplorer()) {
    const std::size_t e =
        static_cast<std::size_t>(std::find(explorers.begin(), explorers.end(), v.name) - explorers.begin());
    for (std::size_t j = 0; j < photographers.size(); ++j) {
      if (j % e_count == e) t.members.push_back(photographers[j]);
    }
    AddToRoute(v, t.shares[e]);
    v.phase = CoveragePhase::kTakeoff;
  } else {
    const std::size_t j =
        static_cast<std::size_t>(std::find(photographers.begin(), photographers.end(), v.name) - photographers.begin());
    t.leader = explorers[j % e_count];
    v.phase = CoveragePhase::kWait;
  }
  v.phase_started_s = v.now_s;
}

sim::PlannerOutput CoveragePlanner::Tick(const sim::Observation& obs) {
  CoverageVehicle& v = vehicle_;
  sim::PlannerOutput out;
  v.last_tick_s = v.now_s;
  v.now_s = obs.time_s;
  v.mission_time_s = obs.mission_time_s;
  v.time_limit_s = obs.time_limit_s;
  v.position_m = obs.state.position_m;
  v.velocity_mps = obs.state.velocity_mps;
  v.yaw_rad = obs.state.yaw_rad;
  if (v.phase == CoveragePhase::kStart) Start(obs);
  if (!obs.alive) return out;
  for (const sim::Message& m : obs.inbox) HandleMessage(m, out);
  if (v.IsExplorer()) {
    const std::vector<Vec3> others = v.team.OthersNear(v.now_s, kHeardRecently_s);
    std::vector<map::MapVoxel> events;
    for (const sim::LidarScan& scan : obs.scans)
      v.map->InsertScan(scan.points_W_m, scan.origin_W_m, v.position_m, others, &events);
    v.team.map_share.Record(events);
  }
  if (v.phase != CoveragePhase::kWait) v.map->MarkSeen(v.position_m);
  ChooseLeader(v);
  Share(out);
  v.pilot.BeginTick();
  Decide(obs, out);
  // An idle vehicle that backed away idles where that took it, once out of reach (held at its old
  // point, it would come back and back away again for good: random:750's changi beside sentosa).
  const bool backed_away = v.pilot.KeepSeparation(out);
  if (v.phase == CoveragePhase::kIdle && (backed_away || v.backed_away)) v.idle_at_m = v.position_m;
  v.backed_away = backed_away;
  v.pilot.EndTick();
  out.status = Status();
  return out;
}

void CoveragePlanner::HandleMessage(const sim::Message& m, sim::PlannerOutput& out) {
  CoverageVehicle& v = vehicle_;
  if (const auto* b = m.payload.As<msg::Beacon>()) {
    if (m.from == v.gcs_name) {
      v.gcs_heard_s = v.now_s;
      const bool known = std::any_of(v.gcs_heard_points.begin(), v.gcs_heard_points.end(),
                                     [&](const Vec3& p) { return (p - v.position_m).norm() < kHeardPointSpacing_m; });
      if (!known) v.gcs_heard_points.push_back(v.position_m);
      return;
    }
    HearTeammate(v, m.from, *b);
    return;
  }
  if (const auto* u = m.payload.As<map::MapUpdate>()) {
    if (v.team.leader.empty() || m.from != v.team.leader) return;
    if (v.map->Apply(*u) && u->begin_entry <= v.map_acknowledged && u->end_entry > v.map_acknowledged)
      v.map_acknowledged = u->end_entry;
    return;
  }
  if (const auto* a = m.payload.As<map::MapUpdateAck>()) {
    if (v.IsExplorer() && a->through_entry <= v.team.map_share.LogSize())
      v.team.map_share.Acknowledge(m.from, a->through_entry);
    return;
  }
  if (const auto* t = m.payload.As<msg::Tour>()) {
    TakeTour(v, m.from, *t, out);
    return;
  }
  if (const auto* a = m.payload.As<msg::TourAck>()) HearTourAck(v, m.from, *a);
}

void CoveragePlanner::Share(sim::PlannerOutput& out) {
  CoverageVehicle& v = vehicle_;
  CoverageTeamLedger& t = v.team;
  if (v.now_s - last_beacon_s_ >= kBeaconPeriod_s) {
    last_beacon_s_ = v.now_s;
    out.outbox.push_back(sim::Message{"", sim::kBroadcast,
                                      msg::Beacon{v.position_m, v.velocity_mps, static_cast<std::uint8_t>(v.phase),
                                                  static_cast<std::uint16_t>(std::min<std::size_t>(v.stop_i, 65535)),
                                                  static_cast<std::uint16_t>(std::min<std::size_t>(
                                                      v.stops.size() - std::min(v.stop_i, v.stops.size()), 65535)),
                                                  t.LeaderIndex(), t.lost_leader}});
  }
  if (v.now_s - last_share_s_ < v.config.tour_repeat_period_s) return;
  last_share_s_ = v.now_s;
  if (v.IsExplorer()) {
    for (const std::string& member : t.members) {
      const auto it = t.others.find(member);
      if (it == t.others.end() || v.now_s - it->second.heard_s > kHeardRecently_s) continue;
      std::optional<map::MapUpdate> update = t.map_share.MakeUpdate(member);
      if (update) out.outbox.push_back(sim::Message{"", member, std::move(*update)});
      const auto tour = t.tours.find(member);
      if (tour != t.tours.end()) out.outbox.push_back(sim::Message{"", member, tour->second});
    }
  }
  if (!t.leader.empty() && v.map_acknowledged > 0) {
    out.outbox.push_back(sim::Message{"", t.leader, map::MapUpdateAck{v.map_acknowledged}});
  }
}

void CoveragePlanner::Decide(const sim::Observation& obs, sim::PlannerOutput& out) {
  CoverageVehicle& v = vehicle_;
  if (v.Airborne() && v.now_s - v.home_way_searched_s >= kHomeWayPeriod_s && v.HomeWayMatters(obs)) {
    v.home_way_searched_s = v.now_s;
    if (const std::optional<double> way_m = v.pilot.WayLength_m(v.home_m)) v.home_way_m = way_m;
  }
  if (v.Airborne() && v.TimeToGoHome(obs)) {
    EnterPhase(v, CoveragePhase::kHome);  // the path to wherever it was going goes too
    v.out_of_time = true;  // for good: the estimate falls on the way home, and must not send it back out
  }
  const PhaseRow& row = CoveragePhaseTable()[static_cast<std::size_t>(v.phase)];
  const PhaseHandler handler = v.IsExplorer() ? row.explorer : row.photographer;
  if (handler != nullptr) handler(v, obs, out);
}

std::string CoveragePlanner::Status() const {
  const CoverageVehicle& v = vehicle_;
  std::ostringstream status;
  status << CoveragePhaseTable()[static_cast<std::size_t>(v.phase)].name;
  if (v.phase == CoveragePhase::kMap) status << " " << v.route_i << "/" << v.route.size();
  if (v.phase == CoveragePhase::kTour) status << " view " << v.stop_i + 1 << "/" << v.stops.size();
  if (v.phase == CoveragePhase::kProbe) status << " " << v.probed_m.size() + 1;
  if (v.phase == CoveragePhase::kTakeoff && v.takeoff_blocker != nullptr) status << ": " << v.takeoff_blocker;
  return status.str();
}

}  // namespace si::coverage
