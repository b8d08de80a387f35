#include "coverage/coverage_planner.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "coverage/tour_split.h"
#include "coverage/view_planning.h"
#include "search/astar.h"

namespace si::coverage {
namespace {

constexpr double kFrontalMmPerPxPerM = 0.2719;  // caric-benchmark.md section 5
constexpr double kBeaconPeriod_s = 0.2;
constexpr double kHeardRecently_s = 1.5;
constexpr double kDecelerationMps2 = 1.2;
constexpr double kGimbalPitchLimit_rad = 80.0 * kPi / 180.0;
constexpr double kCameraBelowBody_m = 0.3;

double Wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

}  // namespace

sim::PlannerOutput CoverageGcsPlanner::Tick(const sim::Observation& obs) {
  sim::PlannerOutput out;
  out.outbox.push_back(sim::Message{"", sim::kBroadcast, msg::Beacon{obs.state.position_m, Vec3::Zero(), 0}});
  return out;
}

CoveragePlanner::CoveragePlanner(const CoverageConfig& config, std::string name, sim::NodeRole role)
    : config_(config), name_(std::move(name)), role_(role) {}

void CoveragePlanner::Init(const sim::Observation& obs) {
  boxes_ = obs.boxes != nullptr ? *obs.boxes : std::vector<OrientedBox>{};
  map_ = std::make_unique<CoverageMap>(config_, boxes_);
  if (obs.r_des_mm_per_px > 0.0) d1_m_ = obs.r_des_mm_per_px / kFrontalMmPerPxPerM;
  start_m_ = obs.state.position_m;
  std::vector<std::string> explorers;
  std::vector<std::string> photographers;
  if (obs.roster != nullptr) {
    for (std::size_t i = 0; i < obs.roster->size(); ++i) {
      const sim::RosterEntry& e = (*obs.roster)[i];
      if (e.name == name_) roster_index_ = i;
      if (e.role == sim::NodeRole::kGcs) gcs_name_ = e.name;
      roster_index_of_[e.name] = i;
      if (e.role == sim::NodeRole::kExplorer) explorers.push_back(e.name);
      if (e.role == sim::NodeRole::kPhotographer) photographers.push_back(e.name);
    }
  }
  home_m_ = start_m_ + Vec3(0, 0, 4.0 + 2.5 * static_cast<double>(roster_index_ > 0 ? roster_index_ - 1 : 0));
  if (explorers.empty()) {
    phase_ = Phase::kIdle;  // nobody maps: nothing can be flown safely
    return;
  }
  const std::size_t e_count = explorers.size();
  if (IsExplorer()) {
    const std::size_t e = static_cast<std::size_t>(
        std::find(explorers.begin(), explorers.end(), name_) - explorers.begin());
    for (std::size_t j = 0; j < photographers.size(); ++j) {
      if (j % e_count == e) members_.push_back(photographers[j]);
    }
    // Each team's share of the boxes is its size.
    std::vector<double> team_sizes(e_count, 1.0);
    for (std::size_t j = 0; j < photographers.size(); ++j) team_sizes[j % e_count] += 1.0;
    std::vector<BoxCluster> all = ShareBoxes(boxes_, team_sizes, 2.0 * config_.orbit_distance_m)[e];
    std::vector<int> mine(all.size());
    for (std::size_t k = 0; k < mine.size(); ++k) mine[k] = static_cast<int>(k);
    // Nearest cluster first, then the nearest to the last.
    Vec3 from = start_m_;
    while (!mine.empty()) {
      std::size_t best = 0;
      double best_d = 1e18;
      for (std::size_t k = 0; k < mine.size(); ++k) {
        const BoxCluster& c = all[static_cast<std::size_t>(mine[k])];
        const double d = (0.5 * (c.min_m + c.max_m) - from).head<2>().norm();
        if (d < best_d) {
          best_d = d;
          best = k;
        }
      }
      const BoxCluster& c = all[static_cast<std::size_t>(mine[best])];
      clusters_.push_back(c);
      const std::vector<Vec3> loop =
          OrbitRoute(c, config_.orbit_distance_m, config_.orbit_layer_spacing_m, config_.min_altitude_m + 2.0, from);
      // OrbitRoute's layers are closed loops of nine points each.
      for (std::size_t k = 9; k <= loop.size(); k += 9) loop_ends_.push_back(route_.size() + k);
      route_.insert(route_.end(), loop.begin(), loop.end());
      if (!loop.empty()) from = loop.back();
      mine.erase(mine.begin() + static_cast<std::ptrdiff_t>(best));
    }
    phase_ = Phase::kTakeoff;
  } else {
    const std::size_t j = static_cast<std::size_t>(
        std::find(photographers.begin(), photographers.end(), name_) - photographers.begin());
    leader_ = explorers[j % e_count];
    phase_ = Phase::kWait;
  }
  phase_started_s_ = now_s_;
}

sim::PlannerOutput CoveragePlanner::Tick(const sim::Observation& obs) {
  sim::PlannerOutput out;
  now_s_ = obs.time_s;
  position_m_ = obs.state.position_m;
  velocity_mps_ = obs.state.velocity_mps;
  yaw_rad_ = obs.state.yaw_rad;
  if (phase_ == Phase::kStart) Init(obs);
  if (!obs.alive) return out;
  for (const sim::Message& m : obs.inbox) HandleMessage(m, out);
  if (IsExplorer()) {
    const std::vector<Vec3> others = OthersNear(kHeardRecently_s);
    std::vector<map::MapVoxel> events;
    for (const sim::LidarScan& scan : obs.scans)
      map_->InsertScan(scan.points_W_m, scan.origin_W_m, position_m_, others, &events);
    share_.Record(events);
  }
  if (phase_ != Phase::kWait) map_->MarkSeen(position_m_);
  Share(out);
  Decide(obs, out);
  KeepSeparation(out);
  std::ostringstream status;
  static constexpr const char* kNames[] = {"start", "wait", "takeoff", "map",    "plan",  "deliver",
                                           "tour",  "home", "idle",    "upload", "follow"};
  status << kNames[static_cast<int>(phase_)];
  if (phase_ == Phase::kMap) status << " " << route_i_ << "/" << route_.size();
  if (phase_ == Phase::kTour) status << " view " << stop_i_ + 1 << "/" << stops_.size();
  out.status = status.str();
  return out;
}

void CoveragePlanner::HandleMessage(const sim::Message& m, sim::PlannerOutput& out) {
  if (const auto* b = m.payload.As<msg::Beacon>()) {
    if (m.from == gcs_name_) {
      gcs_heard_s_ = now_s_;
      gcs_heard_at_m_ = position_m_;
      return;
    }
    others_[m.from] = Other{b->position_m, b->velocity_mps, now_s_, b->phase, b->views_done};
    return;
  }
  if (const auto* u = m.payload.As<map::MapUpdate>()) {
    if (IsExplorer() || m.from != leader_) return;
    if (map_->Apply(*u) && u->begin_entry <= map_acknowledged_ && u->end_entry > map_acknowledged_)
      map_acknowledged_ = u->end_entry;
    return;
  }
  if (const auto* a = m.payload.As<map::MapUpdateAck>()) {
    if (IsExplorer() && a->through_entry <= share_.LogSize()) share_.Acknowledge(m.from, a->through_entry);
    return;
  }
  if (const auto* t = m.payload.As<msg::Tour>()) {
    if (IsExplorer() || m.from != leader_) return;
    if (t->id > last_tour_id_) {  // repeats of a tour already taken change nothing
      if (!have_tour_) first_map_entries_ = t->map_entries;
      have_tour_ = true;
      last_tour_id_ = t->id;
      stops_.insert(stops_.end(), t->stops.begin(), t->stops.end());
    }
    out.outbox.push_back(sim::Message{"", m.from, msg::TourAck{t->id}});
    return;
  }
  if (const auto* a = m.payload.As<msg::TourAck>()) {
    const auto it = tours_.find(m.from);
    if (it != tours_.end() && it->second.id == a->id) tours_.erase(it);
  }
}

void CoveragePlanner::Share(sim::PlannerOutput& out) {
  if (now_s_ - last_beacon_s_ >= kBeaconPeriod_s) {
    last_beacon_s_ = now_s_;
    out.outbox.push_back(sim::Message{"", sim::kBroadcast, msg::Beacon{position_m_, velocity_mps_, static_cast<std::uint8_t>(phase_),
                                static_cast<std::uint16_t>(std::min<std::size_t>(stop_i_, 65535))}});
  }
  if (now_s_ - last_share_s_ < config_.tour_repeat_period_s) return;
  last_share_s_ = now_s_;
  if (IsExplorer()) {
    for (const std::string& member : members_) {
      const auto it = others_.find(member);
      if (it == others_.end() || now_s_ - it->second.heard_s > kHeardRecently_s) continue;
      std::optional<map::MapUpdate> update = share_.MakeUpdate(member);
      if (update) out.outbox.push_back(sim::Message{"", member, std::move(*update)});
      const auto tour = tours_.find(member);
      if (tour != tours_.end()) out.outbox.push_back(sim::Message{"", member, tour->second});
    }
  } else if (map_acknowledged_ > 0) {
    out.outbox.push_back(sim::Message{"", leader_, map::MapUpdateAck{map_acknowledged_}});
  }
}

std::vector<Vec3> CoveragePlanner::OthersNear(double within_s) const {
  std::vector<Vec3> out;
  for (const auto& [name, o] : others_) {
    if (now_s_ - o.heard_s <= within_s) out.push_back(o.position_m);
  }
  return out;
}

bool CoveragePlanner::TimeToGoHome(const sim::Observation& obs) const {
  if (!(obs.time_limit_s > 0.0) || obs.mission_time_s <= 0.0) return false;
  // The way home at two thirds of the transit speed (turns, slowing down, waiting for others), and a
  // margin that grows with the mission (longer missions spread further out).
  const double eta_s = 1.5 * (position_m_ - home_m_).norm() / config_.transit_speed_mps + config_.home_margin_s +
                       config_.home_margin_share * obs.time_limit_s;
  return obs.mission_time_s + eta_s >= obs.time_limit_s;
}

void CoveragePlanner::Decide(const sim::Observation& obs, sim::PlannerOutput& out) {
  const bool airborne = phase_ == Phase::kTakeoff || phase_ == Phase::kMap || phase_ == Phase::kPlan ||
                        phase_ == Phase::kDeliver || phase_ == Phase::kTour || phase_ == Phase::kUpload ||
                        phase_ == Phase::kFollow;
  if (airborne && TimeToGoHome(obs)) {
    phase_ = Phase::kHome;
    phase_started_s_ = now_s_;
    out_of_time_ = true;  // for good: the estimate falls on the way home, and must not send it back out
  }
  const auto enter = [&](Phase p) {
    phase_ = p;
    phase_started_s_ = now_s_;
    path_.clear();
    failed_plans_ = 0;
    if (p == Phase::kTour) stop_started_s_ = now_s_;  // the current view's clock starts again
  };
  switch (phase_) {
    case Phase::kStart:
      return;
    case Phase::kIdle:
      if (stop_i_ < stops_.size() && !out_of_time_ && !TimeToGoHome(obs)) {  // views handed out since
        enter(Phase::kTour);
        Hold(out);
        return;
      }
      if (position_m_.z() > 0.5) {
        sim::Setpoint s;
        s.position_m = home_m_;  // a fixed point: holding wherever it is each tick would let it drift
        s.yaw_rad = yaw_rad_;
        out.setpoint = s;
      }
      return;
    case Phase::kWait: {
      const auto leader = others_.find(leader_);
      const bool leader_heard = leader != others_.end() && now_s_ - leader->second.heard_s <= kHeardRecently_s;
      const bool ready = have_tour_ && map_acknowledged_ >= first_map_entries_;
      if ((ready || (config_.follow_distance_m > 0.0 && leader_heard && map_acknowledged_ > 0)) && !TimeToGoHome(obs))
        enter(Phase::kTakeoff);
      return;
    }
    case Phase::kFollow: {
      if (have_tour_ && map_acknowledged_ >= first_map_entries_) {
        enter(Phase::kTour);
        stop_i_ = 0;
        Hold(out);
        return;
      }
      const auto leader = others_.find(leader_);
      if (leader == others_.end() || now_s_ - leader->second.heard_s > 10.0) {
        if (follow_goal_m_.x() < 1e17) {
          FlyTo(follow_goal_m_, config_.transit_speed_mps, out, 1.0);  // where it was last seen near
        } else {
          Hold(out);
        }
        return;
      }
      // A point follow_distance_m from the explorer on this side, moved only when the explorer has moved
      // well away from it (each move is a new search).
      const Vec3 e = leader->second.position_m;
      Vec3 away = position_m_ - e;
      if (away.norm() < 1e-6) away = Vec3::UnitX();
      const Vec3 goal = e + away.normalized() * config_.follow_distance_m;
      if ((goal - follow_goal_m_).norm() > 0.5 * config_.follow_distance_m) follow_goal_m_ = goal;
      FlyTo(follow_goal_m_, config_.transit_speed_mps, out, 2.0);
      return;
    }
    case Phase::kTakeoff: {
      sim::Setpoint s;
      s.position_m = Vec3(start_m_.x(), start_m_.y(), home_m_.z());
      s.yaw_rad = yaw_rad_;
      out.setpoint = s;
      if (std::abs(position_m_.z() - home_m_.z()) < 0.5) {
        const bool ready = have_tour_ && map_acknowledged_ >= first_map_entries_;
        enter(IsExplorer() ? Phase::kMap : (ready ? Phase::kTour : Phase::kFollow));
        stop_i_ = 0;
      }
      return;
    }
    case Phase::kMap: {
      const bool out_of_time = obs.mission_time_s >= config_.mapping_time_share * obs.time_limit_s;
      if (route_i_ >= route_.size() || out_of_time) {
        final_plan_ = true;
        enter(Phase::kPlan);
        Hold(out);
        return;
      }
      const std::size_t early = static_cast<std::size_t>(config_.early_plan_after_loops);
      const bool loops_done = early > 0 && early <= loop_ends_.size() && route_i_ >= loop_ends_[early - 1];
      const bool early_time = config_.early_plan_time_share > 0.0 &&
                              obs.mission_time_s >= config_.early_plan_time_share * obs.time_limit_s;
      if (!early_planned_ && !members_.empty() && early > 0 && (loops_done || early_time)) {
        early_planned_ = true;
        final_plan_ = false;
        enter(Phase::kPlan);
        Hold(out);
        return;
      }
      const Vec3 goal = route_[route_i_];
      // The camera on the structure meanwhile: the nearest cluster's centre at this height.
      const BoxCluster* nearest = nullptr;
      double best = 1e18;
      for (const BoxCluster& c : clusters_) {
        const double d = (0.5 * (c.min_m + c.max_m) - position_m_).head<2>().norm();
        if (d < best) {
          best = d;
          nearest = &c;
        }
      }
      if (nearest != nullptr) {
        const Vec3 centre = 0.5 * (nearest->min_m + nearest->max_m);
        look_at_m_ = Vec3(centre.x(), centre.y(), std::clamp(position_m_.z(), nearest->min_m.z(), nearest->max_m.z()));
      }
      if (FlyTo(goal, config_.mapping_speed_mps, out, 2.0) || failed_plans_ > 5) {
        ++route_i_;
        path_.clear();
        failed_plans_ = 0;
      }
      if (nearest != nullptr && out.setpoint) Aim(look_at_m_, out);
      return;
    }
    case Phase::kPlan:
      PlanViews(final_plan_);
      if (!tours_.empty()) {
        enter(Phase::kDeliver);
      } else {
        enter(final_plan_ ? Phase::kTour : Phase::kMap);
      }
      Hold(out);
      return;
    case Phase::kDeliver: {
      if (tours_.empty() || now_s_ - phase_started_s_ > config_.rendezvous_timeout_s) {
        enter(final_plan_ ? Phase::kTour : Phase::kMap);  // after an early plan: on with the mapping
        Hold(out);
        return;
      }
      const std::string& member = tours_.begin()->first;
      const auto it = others_.find(member);
      if (it != others_.end() && now_s_ - it->second.heard_s <= kHeardRecently_s) {
        Hold(out);  // in sight: the tour and the map go out every period until acknowledged
        return;
      }
      const Vec3 toward = it != others_.end() ? it->second.position_m : start_m_;
      if (!FlyTo(toward + Vec3(0, 0, 10.0), config_.transit_speed_mps, out, 2.0) && failed_plans_ > 5) {
        tours_.erase(tours_.begin());  // unreachable: that teammate keeps waiting
        failed_plans_ = 0;
      }
      return;
    }
    case Phase::kTour: {
      if (IsExplorer() && final_plan_) TakeOverLostTeammates();
      if (stop_i_ >= stops_.size()) {
        enter(Phase::kHome);
        Hold(out);
        return;
      }
      if (config_.upload_period_s > 0.0 && gcs_heard_at_m_ && now_s_ - gcs_heard_s_ > config_.upload_period_s &&
          now_s_ - phase_started_s_ > config_.upload_period_s &&
          (*gcs_heard_at_m_ - position_m_).norm() <= config_.upload_visit_max_m) {
        enter(Phase::kUpload);
        Hold(out);
        return;
      }
      const msg::Stop& stop = stops_[stop_i_];
      const auto next = [&] {
        ++stop_i_;
        stop_started_s_ = now_s_;
        dwell_since_s_.reset();
        path_.clear();
        failed_plans_ = 0;
      };
      if (now_s_ - stop_started_s_ > config_.give_up_stop_s) {
        next();
        Hold(out);
        return;
      }
      const bool there = FlyTo(stop.position_m, config_.transit_speed_mps, out);
      if ((stop.position_m - position_m_).norm() < 6.0) Aim(stop.target_m, out);
      if (there && velocity_mps_.norm() < config_.settle_speed_mps && Aimed(stop.target_m, obs)) {
        if (!dwell_since_s_) dwell_since_s_ = now_s_;
        if (now_s_ - *dwell_since_s_ >= config_.dwell_s) next();
      }
      return;
    }
    case Phase::kUpload: {
      // Back on the tour once the GCS is heard again (uploaded), or at the spot without it.
      const bool heard = now_s_ - gcs_heard_s_ < 1.5;
      if (heard || FlyTo(*gcs_heard_at_m_, config_.transit_speed_mps, out, 1.0) ||
          now_s_ - phase_started_s_ > config_.give_up_stop_s) {
        enter(Phase::kTour);
        Hold(out);
      }
      return;
    }
    case Phase::kHome:
      if (stop_i_ < stops_.size() && !out_of_time_ && !TimeToGoHome(obs)) {
        enter(Phase::kTour);
        Hold(out);
        return;
      }
      if (FlyTo(home_m_, config_.transit_speed_mps, out)) enter(Phase::kIdle);
      return;
  }
}

void CoveragePlanner::PlanViews(bool final) {
  ++plans_;
  std::vector<OrientedBox> mine;
  for (const BoxCluster& c : clusters_) {
    for (const int b : c.boxes) mine.push_back(boxes_[static_cast<std::size_t>(b)]);
  }
  std::vector<SurfaceVoxel> surface;
  for (const SurfaceVoxel& v : ExtractSurface(*map_, mine)) {
    if (!std::binary_search(covered_.begin(), covered_.end(), v.voxel)) surface.push_back(v);
  }
  ViewParams p;
  p.standoff_m = config_.standoff_share * d1_m_;
  p.max_depth_m = config_.max_view_depth_share * d1_m_;
  p.min_depth_m = config_.min_view_depth_m;
  p.max_incidence_rad = DegToRad(config_.max_incidence_deg);
  p.half_hfov_rad = DegToRad(40.0 - config_.fov_margin_deg);
  p.half_vfov_rad = DegToRad(30.0 - config_.fov_margin_deg);
  p.max_pitch_rad = kGimbalPitchLimit_rad;
  p.candidate_stride_voxels = config_.candidate_stride_voxels;
  p.min_new_coverage = config_.min_new_coverage;
  const std::vector<View> candidates = CandidateViews(*map_, surface, p);
  const std::vector<int> chosen = GreedyCover(candidates, static_cast<int>(surface.size()), p.min_new_coverage);
  std::vector<Vec3> stop_positions;
  std::vector<msg::Stop> all;
  for (const int c : chosen) {
    const View& v = candidates[static_cast<std::size_t>(c)];
    stop_positions.push_back(v.position_m);
    all.push_back(msg::Stop{v.position_m, v.target_m});
    for (const int j : v.covers) covered_.push_back(surface[static_cast<std::size_t>(j)].voxel);
  }
  std::sort(covered_.begin(), covered_.end());
  covered_.erase(std::unique(covered_.begin(), covered_.end()), covered_.end());
  // The team: the explorer itself only in the final plan (before it, it is still mapping).
  std::vector<Vec3> starts;
  if (final) starts.push_back(position_m_);
  for (const std::string& m : members_) {
    const auto it = others_.find(m);
    starts.push_back(it != others_.end() ? it->second.position_m : position_m_);
  }
  if (starts.empty()) return;
  const TourCost cost{config_.transit_speed_mps, 3.0};
  const Vec3 from = final ? position_m_ : starts.front();
  const std::vector<std::vector<int>> pieces = SplitTour(from, stop_positions, static_cast<int>(starts.size()), cost);
  const std::vector<int> assignment = AssignPieces(starts, stop_positions, pieces, cost);
  const auto stops_of = [&](std::size_t member) {
    std::vector<msg::Stop> s;
    for (const int i : pieces[static_cast<std::size_t>(assignment[member])]) s.push_back(all[static_cast<std::size_t>(i)]);
    return s;
  };
  const std::size_t first_member = final ? 1 : 0;
  if (final) {
    const std::vector<msg::Stop> own = stops_of(0);
    stops_.insert(stops_.end(), own.begin(), own.end());
  }
  for (std::size_t k = 0; k < members_.size(); ++k) {
    std::vector<msg::Stop> add = stops_of(k + first_member);
    if (add.empty()) continue;
    msg::Tour& tour = tours_[members_[k]];  // a tour not yet acknowledged is resent with the new views
    tour.id = plans_;
    tour.map_entries = share_.LogSize();
    tour.stops.insert(tour.stops.end(), add.begin(), add.end());
    std::vector<msg::Stop>& given = given_[members_[k]];
    given.insert(given.end(), add.begin(), add.end());
  }
}

void CoveragePlanner::TakeOverLostTeammates() {
  for (const std::string& m : members_) {
    if (taken_over_[m]) continue;
    const auto it = others_.find(m);
    const auto given = given_.find(m);
    if (it == others_.end() || given == given_.end()) continue;
    const bool was_touring = it->second.phase == static_cast<std::uint8_t>(Phase::kTour) ||
                             it->second.phase == static_cast<std::uint8_t>(Phase::kUpload);
    if (!was_touring || now_s_ - it->second.heard_s < config_.teammate_lost_after_s) continue;
    taken_over_[m] = true;
    const std::size_t done = std::min<std::size_t>(it->second.views_done, given->second.size());
    stops_.insert(stops_.end(), given->second.begin() + static_cast<std::ptrdiff_t>(done), given->second.end());
  }
}

bool CoveragePlanner::FlyTo(const Vec3& goal, double speed_mps, sim::PlannerOutput& out, double tolerance_m) {
  if ((goal - position_m_).norm() < tolerance_m) {
    sim::Setpoint s;
    s.position_m = goal;
    s.yaw_rad = yaw_rad_;
    out.setpoint = s;
    return true;
  }
  // A new plan for a new goal, when the way ahead is no longer flyable (the map grew), and now and then
  // for a shorter way through what was mapped since; after a failed search, not before a period.
  const bool new_goal = (goal - path_goal_m_).norm() > 0.3;
  const bool due = now_s_ - last_plan_s_ >= config_.replan_period_s;
  const bool stale = now_s_ - last_plan_s_ >= 5.0 * config_.replan_period_s;
  if (new_goal || (path_.empty() && due) || (!path_.empty() && (stale || (due && !PathAheadFlyable())))) {
    if (!PlanPath(goal)) {
      ++failed_plans_;
      path_.clear();
      Hold(out);
      return false;
    }
  }
  if (path_.empty()) {
    Hold(out);
    return false;
  }
  Follow(speed_mps, out);
  return false;
}

bool CoveragePlanner::PlanPath(const Vec3& goal) {
  last_plan_s_ = now_s_;
  path_goal_m_ = goal;
  const map::VoxelMap& m = map_->voxels();
  const auto nearest_flyable = [&](const Vec3& p, int radius) -> std::optional<VoxelIndex> {
    const VoxelIndex c = m.IndexOf(p);
    if (map_->Flyable(c)) return c;
    std::optional<VoxelIndex> best;
    double best_d = 1e18;
    for (int dz = -radius; dz <= radius; ++dz) {
      for (int dy = -radius; dy <= radius; ++dy) {
        for (int dx = -radius; dx <= radius; ++dx) {
          const VoxelIndex v = c + VoxelIndex{dx, dy, dz};
          if (!map_->Flyable(v)) continue;
          const double d = (m.CenterOf(v) - p).squaredNorm();
          if (d < best_d) {
            best_d = d;
            best = v;
          }
        }
      }
    }
    return best;
  };
  const std::optional<VoxelIndex> start = nearest_flyable(position_m_, 2);
  const std::optional<VoxelIndex> target = nearest_flyable(goal, 2);
  if (!start || !target) return false;
  std::vector<VoxelIndex> obstacles;
  for (const auto& [name, o] : others_) {
    if (now_s_ - o.heard_s > kHeardRecently_s) continue;
    const VoxelIndex v = m.IndexOf(o.position_m);
    obstacles.push_back(v);
    for (const VoxelIndex& d : map::FaceNeighbours()) obstacles.push_back(v + d);
  }
  const VoxelIndex d = m.dims();
  search::GridView view{{{0, 0, 0}, {d.x - 1, d.y - 1, d.z - 1}}, [this](const VoxelIndex& v) { return !map_->Flyable(v); }};
  const search::AStarResult r = search::FindPath(view, *start, *target, obstacles, config_.astar);
  if (r.status != search::SearchStatus::kFound) return false;
  // Shortcut the voxel path where a straight segment stays in flyable space.
  std::vector<Vec3> points;
  for (const VoxelIndex& v : r.path) points.push_back(m.CenterOf(v));
  if (map_->Flyable(*target) && m.IndexOf(goal) == *target) points.back() = goal;
  path_.clear();
  Vec3 anchor = position_m_;
  std::size_t i = 0;
  while (i < points.size()) {
    std::size_t j = points.size() - 1;
    while (j > i && !map_->SegmentFlyable(anchor, points[j])) --j;
    path_.push_back(points[j]);
    anchor = points[j];
    i = j + 1;
  }
  path_i_ = 0;
  return !path_.empty();
}

bool CoveragePlanner::PathAheadFlyable() const {
  Vec3 from = position_m_;
  for (std::size_t k = path_i_; k < path_.size() && k < path_i_ + 3; ++k) {
    // The vehicle's own voxel may be near an obstacle it is leaving: check from the first waypoint on.
    if (k > path_i_ && !map_->SegmentFlyable(from, path_[k])) return false;
    from = path_[k];
  }
  return true;
}

void CoveragePlanner::Follow(double speed_mps, sim::PlannerOutput& out) {
  while (path_i_ + 1 < path_.size() && (path_[path_i_] - position_m_).norm() < 1.0) ++path_i_;
  const Vec3 target = path_[path_i_];
  const Vec3 to = target - position_m_;
  const double distance = to.norm();
  double remaining = distance;
  for (std::size_t k = path_i_ + 1; k < path_.size(); ++k) remaining += (path_[k] - path_[k - 1]).norm();
  sim::Setpoint s;
  s.yaw_rad = yaw_rad_;
  if (remaining < 1.5 || distance < 1e-6) {
    s.position_m = path_.back();  // the last metre on a position setpoint
    out.setpoint = s;
    return;
  }
  double v = std::min(speed_mps, std::sqrt(2.0 * kDecelerationMps2 * remaining));
  if (path_i_ + 1 < path_.size() && distance < 3.0) {
    const Vec3 next = path_[path_i_ + 1] - target;
    const double cosine = next.norm() > 1e-6 ? to.normalized().dot(next.normalized()) : 1.0;
    v = std::min(v, std::max(1.0, speed_mps * 0.5 * (1.0 + cosine)));
  }
  s.position_m = Vec3::Zero();  // velocity mode: the direction is recomputed toward the target each tick
  s.velocity_mps = to / distance * v;
  if (std::hypot(to.x(), to.y()) > 0.5) s.yaw_rad = std::atan2(to.y(), to.x());
  out.setpoint = s;
}

void CoveragePlanner::KeepSeparation(sim::PlannerOutput& out) const {
  if (!out.setpoint || phase_ == Phase::kWait || phase_ == Phase::kTakeoff) return;
  const bool velocity_mode = out.setpoint->position_m.norm() < 0.01;
  const Vec3 heading = velocity_mode ? out.setpoint->velocity_mps : Vec3(out.setpoint->position_m - position_m_);
  const double yaw = out.setpoint->yaw_rad;
  for (const auto& [name, o] : others_) {
    const double age_s = now_s_ - o.heard_s;
    if (age_s > kHeardRecently_s) continue;
    const auto it = roster_index_of_.find(name);
    if (it == roster_index_of_.end()) continue;
    const Vec3 to = o.position_m + o.velocity_mps * age_s - position_m_;
    const double d = to.norm();
    if (d >= config_.separation_m || d < 1e-6) continue;
    if (it->second < roster_index_) {
      // Give way: back off from it at 1.5 m/s if that is flyable, else hold.
      const Vec3 away = -to / d;
      const Vec3 back = position_m_ + away * 1.5;
      if (map_->SegmentFlyable(position_m_ + away * 0.5, back)) {
        sim::Setpoint s;
        s.position_m = Vec3::Zero();
        s.velocity_mps = away * 1.5;
        s.yaw_rad = yaw;
        out.setpoint = s;
      } else {
        Hold(out);
        out.setpoint->yaw_rad = yaw;
      }
      return;
    }
    if (heading.dot(to) > 0.0 && d < 0.6 * config_.separation_m) {
      Hold(out);
      out.setpoint->yaw_rad = yaw;
      return;
    }
  }
}

void CoveragePlanner::Hold(sim::PlannerOutput& out) const {
  sim::Setpoint s;
  s.position_m = position_m_;
  s.yaw_rad = yaw_rad_;
  out.setpoint = s;
}

CoveragePlanner::AimAngles CoveragePlanner::AimAt(const Vec3& target_m) const {
  const Vec3 d = target_m - (position_m_ - Vec3(0, 0, kCameraBelowBody_m));
  const double horizontal = std::hypot(d.x(), d.y());
  AimAngles a;
  a.pitch_rad = std::clamp(std::atan2(-d.z(), horizontal), -kGimbalPitchLimit_rad, kGimbalPitchLimit_rad);
  if (horizontal > 0.3) a.body_yaw_rad = std::atan2(d.y(), d.x());
  return a;
}

void CoveragePlanner::Aim(const Vec3& target_m, sim::PlannerOutput& out) const {
  const AimAngles a = AimAt(target_m);
  sim::GimbalCommand g;
  g.pitch = a.pitch_rad;
  g.yaw = 0.0;
  out.gimbal = g;
  if (out.setpoint && a.body_yaw_rad) out.setpoint->yaw_rad = *a.body_yaw_rad;
}

bool CoveragePlanner::Aimed(const Vec3& target_m, const sim::Observation& obs) const {
  const AimAngles a = AimAt(target_m);
  const double yaw_error = a.body_yaw_rad ? Wrap(*a.body_yaw_rad - yaw_rad_) : 0.0;
  return std::abs(yaw_error) < config_.aim_tolerance_rad &&
         std::abs(obs.gimbal.pitch_rad - a.pitch_rad) < config_.aim_tolerance_rad &&
         std::abs(obs.gimbal.yaw_rad) < config_.aim_tolerance_rad;
}

}  // namespace si::coverage
