#include "coverage/coverage_planner.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "coverage/tour_split.h"
#include "coverage/tour_update.h"
#include "coverage/view_planning.h"
#include "search/astar.h"

namespace si::coverage {
namespace {

constexpr double kFrontalMmPerPxPerM = 0.2719;  // caric-benchmark.md section 5
constexpr double kBeaconPeriod_s = 0.2;
constexpr double kHeardRecently_s = 1.5;
constexpr double kGimbalPitchLimit_rad = 80.0 * kPi / 180.0;
constexpr double kCameraBelowBody_m = 0.3;
constexpr std::uint16_t kWorthSharing = 6;        // an explorer with this many views left has some to share
constexpr double kBlurFreeSpeedPerDepth = 0.272;  // 1/s: coverage-strategy.md, "Blur"
constexpr double kHeardPointSpacing_m = 3.0;      // places the GCS was heard from, kept this far apart
constexpr double kDefaultViewTime_s = 4.0;        // a view's share of a tour, until one's own pace is known
constexpr double kHomeAllowance_s = 60.0;         // ... and the way home, when planning reserve views
constexpr double kAdoptedMappingShare = 0.7;      // of the time limit: the deadline for adopted boxes
constexpr std::uint8_t kNoLeader = msg::Beacon::kNone;
constexpr int kPocketExpansions = 1500;  // the search back from a goal, before the one from the start

double Wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// An explorer in one of these phases has not made its final plan yet.
bool Mapping(CoveragePlanner::Phase p) {
  using P = CoveragePlanner::Phase;
  return p == P::kTakeoff || p == P::kMap || p == P::kPlan || p == P::kDeliver;
}

}  // namespace

sim::PlannerOutput CoverageGcsPlanner::Tick(const sim::Observation& obs) {
  sim::PlannerOutput out;
  out.outbox.push_back(sim::Message{"", sim::kBroadcast, msg::Beacon{obs.state.position_m, Vec3::Zero(), 0}});
  return out;
}

CoveragePlanner::CoveragePlanner(const CoverageConfig& config, std::string name, sim::NodeRole role)
    : config_(config), name_(std::move(name)), role_(role) {
  search::SeparationConfig separation;
  separation.separation_m = config.separation_m;
  separation.heard_within_s = kHeardRecently_s;
  separation_ = search::SeparationKeeper(separation);
}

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
  explorers_ = explorers;
  if (IsExplorer()) {
    const std::size_t e =
        static_cast<std::size_t>(std::find(explorers.begin(), explorers.end(), name_) - explorers.begin());
    for (std::size_t j = 0; j < photographers.size(); ++j) {
      if (j % e_count == e) members_.push_back(photographers[j]);
    }
    // Each team's share of the boxes is its size.
    std::vector<double> team_sizes(e_count, 1.0);
    for (std::size_t j = 0; j < photographers.size(); ++j) team_sizes[j % e_count] += 1.0;
    shares_ = ShareBoxes(boxes_, team_sizes, 2.0 * config_.orbit_distance_m);
    AddToRoute(shares_[e]);
    phase_ = Phase::kTakeoff;
  } else {
    const std::size_t j =
        static_cast<std::size_t>(std::find(photographers.begin(), photographers.end(), name_) - photographers.begin());
    leader_ = explorers[j % e_count];
    phase_ = Phase::kWait;
  }
  phase_started_s_ = now_s_;
}

void CoveragePlanner::AddToRoute(const std::vector<BoxCluster>& all) {
  std::vector<int> mine(all.size());
  for (std::size_t k = 0; k < mine.size(); ++k) mine[k] = static_cast<int>(k);
  // Nearest cluster first, then the nearest to the last.
  Vec3 from = route_.empty() ? position_m_ : route_.back();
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
}

void CoveragePlanner::Adopt(std::size_t lost_explorer) {
  if (lost_explorer >= shares_.size() || adopted_.count(lost_explorer) != 0) return;
  if (explorers_[lost_explorer] == name_) return;
  adopted_.insert(lost_explorer);
  AddToRoute(shares_[lost_explorer]);
  if (phase_ != Phase::kMap && phase_ != Phase::kTakeoff && phase_ != Phase::kStart) {
    // Its mapping is done: back to mapping the lost explorer's boxes, then a final plan again.
    final_plan_ = false;
    phase_ = Phase::kMap;
    phase_started_s_ = now_s_;
    path_.clear();
  }
}

std::uint8_t CoveragePlanner::LeaderIndex() const {
  const auto it = roster_index_of_.find(leader_);
  return leader_.empty() || it == roster_index_of_.end() ? kNoLeader : static_cast<std::uint8_t>(it->second);
}

void CoveragePlanner::ChooseLeader() {
  if (explorers_.empty()) return;
  const bool out_of_views = stop_i_ >= stops_.size();
  if (!out_of_views || phase_ == Phase::kStart || out_of_time_) return;
  // An explorer helps another once its own mapping and views are done (and its team has none in sight).
  if (IsExplorer() && !(final_plan_ && (phase_ == Phase::kHome || phase_ == Phase::kIdle || phase_ == Phase::kFollow)))
    return;
  const auto leader = others_.find(leader_);
  const double silent_s = leader != others_.end() ? now_s_ - leader->second.heard_s : now_s_;
  const bool helping_none = IsExplorer() && leader_.empty();
  // Lost: not heard for long while this vehicle kept near it (following it) and is near where it was
  // last heard (a live explorer there would be heard).
  const bool near_it = phase_ == Phase::kFollow;
  const bool near_last_heard = leader != others_.end() &&
                               (leader->second.position_m - position_m_).norm() < 2.0 * config_.follow_distance_m + 5.0;
  const bool lost = near_it && near_last_heard && silent_s > config_.teammate_lost_after_s;
  const bool idle =
      helping_none || (leader != others_.end() && silent_s <= kHeardRecently_s && !LeaderHasWork(kHeardRecently_s) &&
                       (phase_ == Phase::kFollow || phase_ == Phase::kHome || phase_ == Phase::kIdle));
  if (!lost && !idle) return;
  // Another explorer with work: the one heard most recently with the most views left.
  std::string best;
  double best_rank = -1e18;
  for (const std::string& e : explorers_) {
    if (e == leader_ || e == name_) continue;
    const auto it = others_.find(e);
    if (it == others_.end()) continue;
    const double age_s = now_s_ - it->second.heard_s;
    if (idle && age_s > kHeardRecently_s) continue;
    const auto phase = static_cast<Phase>(it->second.phase);
    const bool mapping = Mapping(phase);
    if (!mapping && it->second.views_left < kWorthSharing) continue;
    const double rank = -age_s + 0.01 * it->second.views_left;
    if (rank > best_rank) {
      best_rank = rank;
      best = e;
    }
  }
  if (best.empty()) return;
  if (lost) lost_leader_ = static_cast<std::uint8_t>(roster_index_of_[leader_]);
  leader_ = best;
  // A new explorer's tours and map log start from nothing.
  stops_.clear();
  stop_i_ = 0;
  last_tour_id_ = 0;
  applied_done_ = 0;
  have_tour_ = false;
  map_acknowledged_ = 0;
  first_map_entries_ = 0;
  follow_goal_m_ = Vec3::Constant(1e18);
  if (phase_ != Phase::kWait) {
    phase_ = Phase::kFollow;
    phase_started_s_ = now_s_;
    path_.clear();
  }
}

sim::PlannerOutput CoveragePlanner::Tick(const sim::Observation& obs) {
  sim::PlannerOutput out;
  last_tick_s_ = now_s_;
  now_s_ = obs.time_s;
  mission_time_s_ = obs.mission_time_s;
  time_limit_s_ = obs.time_limit_s;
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
  ChooseLeader();
  Share(out);
  held_ = false;
  Decide(obs, out);
  KeepSeparation(out);
  if (!held_) hold_m_.reset();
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
      const bool known = std::any_of(gcs_heard_points_.begin(), gcs_heard_points_.end(),
                                     [&](const Vec3& p) { return (p - position_m_).norm() < kHeardPointSpacing_m; });
      if (!known) gcs_heard_points_.push_back(position_m_);
      return;
    }
    others_[m.from] = Other{b->position_m, b->velocity_mps, now_s_, b->phase, b->views_done, b->views_left};
    if (IsExplorer() && b->leader != kNoLeader) {
      const auto member = std::find(members_.begin(), members_.end(), m.from);
      const bool mine = b->leader == roster_index_;
      if (mine && member == members_.end()) {
        members_.push_back(m.from);  // it joins this team, its tours and map from nothing
        given_.erase(m.from);
        tours_.erase(m.from);
        share_.Forget(m.from);
      } else if (!mine && member != members_.end()) {
        members_.erase(member);  // it has left for another explorer (with nothing left to do here)
        tours_.erase(m.from);
      }
      if (mine && b->lost_leader != kNoLeader) {
        const auto e = std::find_if(explorers_.begin(), explorers_.end(), [&](const std::string& n) {
          const auto it = roster_index_of_.find(n);
          return it != roster_index_of_.end() && it->second == b->lost_leader;
        });
        // Unless this explorer has heard the lost one since (it only flew out of that teammate's sight).
        const auto heard = e != explorers_.end() ? others_.find(*e) : others_.end();
        const bool heard_lately =
            heard != others_.end() && now_s_ - heard->second.heard_s < config_.teammate_lost_after_s;
        if (e != explorers_.end() && !heard_lately) Adopt(static_cast<std::size_t>(e - explorers_.begin()));
      }
    }
    return;
  }
  if (const auto* u = m.payload.As<map::MapUpdate>()) {
    if (leader_.empty() || m.from != leader_) return;
    if (map_->Apply(*u) && u->begin_entry <= map_acknowledged_ && u->end_entry > map_acknowledged_)
      map_acknowledged_ = u->end_entry;
    return;
  }
  if (const auto* a = m.payload.As<map::MapUpdateAck>()) {
    if (IsExplorer() && a->through_entry <= share_.LogSize()) share_.Acknowledge(m.from, a->through_entry);
    return;
  }
  if (const auto* t = m.payload.As<msg::Tour>()) {
    if (leader_.empty() || m.from != leader_) return;
    if (t->id > last_tour_id_) {  // repeats of a tour already taken change nothing
      if (!have_tour_) first_map_entries_ = t->map_entries;
      have_tour_ = true;
      last_tour_id_ = t->id;
      applied_done_ = static_cast<std::uint32_t>(std::min(stop_i_, stops_.size()));
      const std::optional<msg::Stop> current =
          stop_i_ < stops_.size() ? std::optional<msg::Stop>(stops_[stop_i_]) : std::nullopt;
      stops_ = ApplyTour(stops_, stop_i_, t->from_view, t->stops);
      if (stop_i_ < stops_.size() && (!current || !SameStop(*current, stops_[stop_i_]))) {
        stop_started_s_ = now_s_;  // another view next: its clock starts now
        dwell_since_s_.reset();
        path_.clear();
      }
    }
    if (t->id == last_tour_id_) out.outbox.push_back(sim::Message{"", m.from, msg::TourAck{t->id, applied_done_}});
    return;
  }
  if (const auto* a = m.payload.As<msg::TourAck>()) {
    const auto it = tours_.find(m.from);
    if (it != tours_.end() && it->second.id == a->id) {
      std::vector<msg::Stop>& given = given_[m.from];
      given = ApplyTour(given, a->done_when_applied, it->second.from_view, it->second.stops);
      tours_.erase(it);
    }
  }
}

void CoveragePlanner::Share(sim::PlannerOutput& out) {
  if (now_s_ - last_beacon_s_ >= kBeaconPeriod_s) {
    last_beacon_s_ = now_s_;
    out.outbox.push_back(sim::Message{"", sim::kBroadcast,
                                      msg::Beacon{position_m_, velocity_mps_, static_cast<std::uint8_t>(phase_),
                                                  static_cast<std::uint16_t>(std::min<std::size_t>(stop_i_, 65535)),
                                                  static_cast<std::uint16_t>(std::min<std::size_t>(
                                                      stops_.size() - std::min(stop_i_, stops_.size()), 65535)),
                                                  LeaderIndex(), lost_leader_}});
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
  }
  if (!leader_.empty() && map_acknowledged_ > 0) {
    out.outbox.push_back(sim::Message{"", leader_, map::MapUpdateAck{map_acknowledged_}});
  }
}

bool CoveragePlanner::LeaderHasWork(double heard_within_s) const {
  const auto it = others_.find(leader_);
  if (it == others_.end() || now_s_ - it->second.heard_s > heard_within_s) return false;
  const auto phase = static_cast<Phase>(it->second.phase);
  const bool mapping = Mapping(phase);
  return mapping || ((phase == Phase::kTour || phase == Phase::kUpload) && it->second.views_left >= kWorthSharing);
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
        // A fixed point: holding wherever it is each tick would let it drift.
        out.setpoint = sim::Setpoint::HoldAt(home_m_, yaw_rad_);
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
      if (have_tour_ && map_acknowledged_ >= first_map_entries_ && stop_i_ < stops_.size()) {
        enter(Phase::kTour);
        Hold(out);
        return;
      }
      const auto leader = others_.find(leader_);
      const bool leader_heard = leader != others_.end() && now_s_ - leader->second.heard_s <= kHeardRecently_s;
      if (have_tour_ && leader_heard && !LeaderHasWork(kHeardRecently_s)) {
        enter(Phase::kHome);  // its explorer neither maps nor has views left to share
        Hold(out);
        return;
      }
      if (leader == others_.end() || now_s_ - leader->second.heard_s > 10.0) {
        // Where it was last seen near (or, for an explorer just joined, where it was last heard).
        if (follow_goal_m_.x() > 1e17 && leader != others_.end()) follow_goal_m_ = leader->second.position_m;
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
      FlyTo(follow_goal_m_, std::max(config_.transit_speed_mps, config_.mapping_speed_mps), out,
            2.0);  // it maps at that speed
      return;
    }
    case Phase::kTakeoff: {
      out.setpoint = sim::Setpoint::HoldAt(Vec3(start_m_.x(), start_m_.y(), home_m_.z()), yaw_rad_);
      if (std::abs(position_m_.z() - home_m_.z()) < 0.5) {
        const bool ready = have_tour_ && map_acknowledged_ >= first_map_entries_;
        enter(IsExplorer() ? Phase::kMap : (ready ? Phase::kTour : Phase::kFollow));
      }
      return;
    }
    case Phase::kMap: {
      // A lost explorer's boxes, adopted, may be mapped later.
      const double share =
          adopted_.empty() ? config_.mapping_time_share : std::max(config_.mapping_time_share, kAdoptedMappingShare);
      const bool out_of_time = obs.mission_time_s >= share * obs.time_limit_s;
      if (route_i_ >= route_.size() || out_of_time) {
        final_plan_ = true;
        last_view_plan_s_ = now_s_;
        enter(Phase::kPlan);
        Hold(out);
        return;
      }
      const std::size_t early = static_cast<std::size_t>(config_.early_plan_after_loops);
      const bool loops_done = early > 0 && early <= loop_ends_.size() && route_i_ >= loop_ends_[early - 1];
      const bool early_time =
          config_.early_plan_time_share > 0.0 && obs.mission_time_s >= config_.early_plan_time_share * obs.time_limit_s;
      if (!early_planned_ && !members_.empty() && early > 0 && (loops_done || early_time)) {
        early_planned_ = true;
        final_plan_ = false;
        last_view_plan_s_ = now_s_;
        enter(Phase::kPlan);
        Hold(out);
        return;
      }
      if (early_planned_ && config_.plan_period_s > 0.0 && now_s_ - last_view_plan_s_ >= config_.plan_period_s) {
        last_view_plan_s_ = now_s_;
        PlanViews(false, false);  // for the teammates in sight; their tours go out with the map while it maps on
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
      // Everyone shares the first plan and the first final one (delivered by flying to each); a final
      // plan after adopting a lost explorer's boxes, those in sight.
      PlanViews(final_plan_, !final_plan_ || !final_planned_);
      if (final_plan_) final_planned_ = true;
      if (!tours_.empty()) {
        enter(Phase::kDeliver);
      } else {
        enter(final_plan_ ? Phase::kTour : Phase::kMap);
      }
      Hold(out);
      return;
    case Phase::kDeliver: {
      if (tours_.empty() || now_s_ - phase_started_s_ > config_.rendezvous_timeout_s) {
        if (final_plan_) {
          while (!tours_.empty()) GiveUpDelivery(tours_.begin()->first);
        }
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
        if (final_plan_) {
          GiveUpDelivery(member);  // unreachable: that teammate flies what it holds
        } else {
          tours_.erase(tours_.begin());
        }
        failed_plans_ = 0;
      }
      return;
    }
    case Phase::kTour: {
      if (IsExplorer() && final_plan_ && leader_.empty()) {
        TakeOverLostTeammates();
        // Now and then, and whenever a teammate in sight has run out of views: everything not yet done
        // is shared again among those in sight (the lidar maps on meanwhile: new surface joins in).
        bool idle_member = false;
        for (const std::string& m : members_) {
          const auto it = others_.find(m);
          idle_member =
              idle_member || (it != others_.end() && now_s_ - it->second.heard_s <= kHeardRecently_s &&
                              it->second.phase == static_cast<std::uint8_t>(Phase::kFollow) && tours_.count(m) == 0);
        }
        // Out of views itself while a teammate in sight has some: share again now.
        bool member_busy = false;
        for (const std::string& m : members_) {
          const auto it = others_.find(m);
          member_busy = member_busy || (it != others_.end() && now_s_ - it->second.heard_s <= kHeardRecently_s &&
                                        it->second.views_left >= kWorthSharing && tours_.count(m) == 0);
        }
        idle_member = idle_member || (stop_i_ >= stops_.size() && member_busy);
        const bool due = config_.plan_period_s > 0.0 && now_s_ - last_view_plan_s_ >= config_.plan_period_s;
        if (config_.replan_tours && (due || (idle_member && now_s_ - last_view_plan_s_ >= 5.0))) {
          last_view_plan_s_ = now_s_;
          PlanViews(true, false);
        }
      }
      if (stop_i_ >= stops_.size()) {
        // Out of views while its explorer still maps or has views left: back with it for the next plan.
        enter(!leader_.empty() && LeaderHasWork(30.0) ? Phase::kFollow : Phase::kHome);
        Hold(out);
        return;
      }
      if (config_.upload_period_s > 0.0 && !gcs_heard_points_.empty() &&
          now_s_ - gcs_heard_s_ > config_.upload_period_s && now_s_ - phase_started_s_ > config_.upload_period_s) {
        // The nearest place it has heard the GCS from.
        const Vec3 nearest =
            *std::min_element(gcs_heard_points_.begin(), gcs_heard_points_.end(), [&](const Vec3& a, const Vec3& b) {
              return (a - position_m_).squaredNorm() < (b - position_m_).squaredNorm();
            });
        if ((nearest - position_m_).norm() <= config_.upload_visit_max_m) {
          upload_goal_m_ = nearest;
          enter(Phase::kUpload);
          Hold(out);
          return;
        }
      }
      const msg::Stop& stop = stops_[stop_i_];
      tour_time_s_ += now_s_ - last_tick_s_;
      const auto next = [&] {
        ++tour_views_;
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
      // Slow enough for a sharp capture at the stand-off (q_blur = 1 up to 0.272 d per second, with a
      // margin), and one capture period held: captures are automatic.
      const double settle_mps =
          std::min(config_.settle_speed_mps, 0.9 * kBlurFreeSpeedPerDepth * config_.standoff_share * d1_m_);
      if (there && velocity_mps_.norm() < settle_mps && Aimed(stop.target_m, obs)) {
        if (!dwell_since_s_) dwell_since_s_ = now_s_;
        if (now_s_ - *dwell_since_s_ >= config_.dwell_s) next();
      }
      return;
    }
    case Phase::kUpload: {
      // Back on the tour once the GCS is heard again (uploaded), or at the spot without it.
      const bool heard = now_s_ - gcs_heard_s_ < 1.5;
      if (heard || FlyTo(upload_goal_m_, config_.transit_speed_mps, out, 1.0) ||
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

std::vector<msg::Stop> CoveragePlanner::NewViews() {
  std::vector<OrientedBox> mine;
  for (const BoxCluster& c : clusters_) {
    for (const int b : c.boxes) mine.push_back(boxes_[static_cast<std::size_t>(b)]);
  }
  std::vector<SurfaceVoxel> fresh;
  for (const SurfaceVoxel& v : ExtractSurface(*map_, mine)) {
    if (!std::binary_search(covered_.begin(), covered_.end(), v.voxel)) fresh.push_back(v);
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
  // Surface mapped since the last plan that the views planned before see already (it lies next to what
  // they were planned for) needs no view of its own.
  const std::vector<char> seen = SeenByAny(*map_, fresh, planned_views_, p);
  std::vector<SurfaceVoxel> surface;
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    if (seen[i] != 0) {
      covered_.push_back(fresh[i].voxel);
    } else {
      surface.push_back(fresh[i]);
    }
  }
  const std::vector<View> candidates = CandidateViews(*map_, surface, p);
  const std::vector<int> chosen = GreedyCover(candidates, static_cast<int>(surface.size()), p.min_new_coverage);
  // A view whose new surface is a small share of its footprint at the stand-off waits in the reserve
  // until the team has time for it.
  const double footprint_voxels =
      1.678 * 1.155 * p.standoff_m * p.standoff_m / (config_.voxel_size_m * config_.voxel_size_m);
  const double main_gain = config_.main_view_share * footprint_voxels;
  std::vector<char> taken(surface.size(), 0);
  std::vector<msg::Stop> views;
  for (const int c : chosen) {
    const View& v = candidates[static_cast<std::size_t>(c)];
    int gain = 0;
    for (const int j : v.covers) {
      gain += taken[static_cast<std::size_t>(j)] == 0 ? 1 : 0;
      taken[static_cast<std::size_t>(j)] = 1;
      covered_.push_back(surface[static_cast<std::size_t>(j)].voxel);
    }
    planned_views_.emplace_back(v.position_m, v.target_m);
    if (gain >= main_gain) {
      views.push_back(msg::Stop{v.position_m, v.target_m});
    } else {
      reserve_.push_back({msg::Stop{v.position_m, v.target_m}, gain});
    }
  }
  std::stable_sort(reserve_.begin(), reserve_.end(),
                   [](const Reserved& a, const Reserved& b) { return a.gain > b.gain; });
  std::sort(covered_.begin(), covered_.end());
  covered_.erase(std::unique(covered_.begin(), covered_.end()), covered_.end());
  return views;
}

std::size_t CoveragePlanner::ViewsDone(const std::string& member) const {
  const auto it = others_.find(member);
  const auto given = given_.find(member);
  if (it == others_.end() || given == given_.end()) return 0;
  return std::min<std::size_t>(it->second.views_done, given->second.size());
}

void CoveragePlanner::PlanViews(bool with_self, bool everyone) {
  ++plans_;
  // Who shares this plan: the explorer itself once it has stopped mapping (`with_self`), and every
  // teammate (`everyone`: the explorer flies to those out of sight to deliver) or those in sight. With
  // re-planning, their views not yet done join the new ones and everything is shared again; without
  // it, the new views are appended to what each one holds.
  std::vector<std::string> sharing;
  for (const std::string& m : members_) {
    const auto it = others_.find(m);
    const bool in_sight = it != others_.end() && now_s_ - it->second.heard_s <= kHeardRecently_s;
    // A teammate whose last tour is not yet acknowledged may or may not fly it: what it holds is not
    // known, so it keeps that tour.
    if (config_.replan_tours && tours_.count(m) != 0) continue;
    if (everyone || in_sight) sharing.push_back(m);
  }
  if (!with_self && sharing.empty()) {
    --plans_;
    return;  // nobody to hand views to: the surface stays for the next plan
  }
  std::vector<msg::Stop> pool = NewViews();
  if (config_.replan_tours) {
    if (with_self)
      pool.insert(pool.end(), stops_.begin() + static_cast<std::ptrdiff_t>(std::min(stop_i_, stops_.size())),
                  stops_.end());
    for (const std::string& m : sharing) {
      const auto given = given_.find(m);
      if (given == given_.end()) continue;
      pool.insert(pool.end(), given->second.begin() + static_cast<std::ptrdiff_t>(ViewsDone(m)), given->second.end());
    }
  }
  // Reserve views while the pool leaves those sharing it time: each view at the explorer's own pace so
  // far (kDefaultViewTime_s until it has one), before the way home.
  if (time_limit_s_ > 0.0 && !reserve_.empty()) {
    const double sharers = static_cast<double>(sharing.size() + (with_self ? 1 : 0));
    const double pace_s = tour_views_ >= 10 ? tour_time_s_ / static_cast<double>(tour_views_) : kDefaultViewTime_s;
    const double left_s = time_limit_s_ - mission_time_s_ - config_.home_margin_s -
                          config_.home_margin_share * time_limit_s_ - kHomeAllowance_s;
    while (!reserve_.empty() && static_cast<double>(pool.size() + 1) * pace_s <= sharers * left_s) {
      pool.push_back(reserve_.front().stop);
      reserve_.erase(reserve_.begin());
    }
  }
  std::vector<Vec3> starts;
  if (with_self) starts.push_back(position_m_);
  for (const std::string& m : sharing) {
    const auto it = others_.find(m);
    starts.push_back(it != others_.end() ? it->second.position_m : position_m_);
  }
  if (starts.empty()) return;
  std::vector<Vec3> stop_positions;
  for (const msg::Stop& v : pool) stop_positions.push_back(v.position_m);
  const TourCost cost{config_.transit_speed_mps, 3.0};
  const Vec3 from = with_self ? position_m_ : starts.front();
  const std::vector<std::vector<int>> pieces = SplitTour(from, stop_positions, static_cast<int>(starts.size()), cost);
  const std::vector<int> assignment = AssignPieces(starts, stop_positions, pieces, cost);
  const auto stops_of = [&](std::size_t member) {
    std::vector<msg::Stop> s;
    for (const int i : pieces[static_cast<std::size_t>(assignment[member])])
      s.push_back(pool[static_cast<std::size_t>(i)]);
    return s;
  };
  const std::size_t first_member = with_self ? 1 : 0;
  if (with_self) {
    const std::vector<msg::Stop> own = stops_of(0);
    if (config_.replan_tours) stops_.resize(std::min(stop_i_, stops_.size()));
    stops_.insert(stops_.end(), own.begin(), own.end());
  }
  for (std::size_t k = 0; k < sharing.size(); ++k) {
    const std::string& member = sharing[k];
    std::vector<msg::Stop> add = stops_of(k + first_member);
    const auto pending = tours_.find(member);
    if (!config_.replan_tours && pending != tours_.end()) {
      // Not yet acknowledged: resent with the new views after its own.
      pending->second.id = plans_;
      pending->second.map_entries = share_.LogSize();
      pending->second.stops.insert(pending->second.stops.end(), add.begin(), add.end());
      continue;
    }
    if (!config_.replan_tours && add.empty()) continue;
    msg::Tour tour;
    tour.id = plans_;
    tour.map_entries = share_.LogSize();
    const auto given = given_.find(member);
    const std::size_t held = given != given_.end() ? given->second.size() : 0;
    tour.from_view = static_cast<std::uint32_t>(config_.replan_tours ? ViewsDone(member) : held);
    tour.stops = std::move(add);
    tours_[member] = std::move(tour);
  }
}

void CoveragePlanner::GiveUpDelivery(const std::string& member) {
  const auto tour = tours_.find(member);
  if (tour == tours_.end()) return;
  const auto given = given_.find(member);
  const std::size_t done = ViewsDone(member);
  for (const msg::Stop& s : tour->second.stops) {
    const bool held =
        given != given_.end() && std::any_of(given->second.begin() + static_cast<std::ptrdiff_t>(done),
                                             given->second.end(), [&](const msg::Stop& h) { return SameStop(h, s); });
    if (!held) stops_.push_back(s);
  }
  tours_.erase(tour);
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
    out.setpoint = sim::Setpoint::HoldAt(goal, yaw_rad_);
    return true;
  }
  // A new plan for a new goal, when the way ahead is no longer flyable (the map grew), and now and then
  // for a shorter way through what was mapped since; after a failed search, not before a period.
  const bool new_goal = (goal - path_goal_m_).norm() > 0.3;
  // After failed searches, each retry waits one period longer (a goal out of reach costs a whole
  // search each time).
  const bool due = now_s_ - last_plan_s_ >= config_.replan_period_s * (1.0 + std::min(failed_plans_, 4));
  const bool stale = now_s_ - last_plan_s_ >= 10.0 * config_.replan_period_s;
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
  search::GridView view{{{0, 0, 0}, {d.x - 1, d.y - 1, d.z - 1}},
                        [this](const VoxelIndex& v) { return !map_->Flyable(v); }};
  // First a small search back from the goal: a goal in a pocket cut off from the start (behind unseen
  // space, say) is known unreachable once that search runs out of voxels, where the search from the
  // start would spend its whole budget; a goal near the start is found at once.
  search::AStarConfig small = config_.astar;
  small.max_expansions = std::min(config_.astar.max_expansions, kPocketExpansions);
  search::AStarResult r = search::FindPath(view, *target, *start, obstacles, small);
  if (r.status == search::SearchStatus::kFound) {
    std::reverse(r.path.begin(), r.path.end());
  } else if (r.status != search::SearchStatus::kNoPath) {  // its budget spent, or an end blocked as a goal
    r = search::FindPath(view, *start, *target, obstacles, config_.astar);
  }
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
    // The vehicle's own voxel may be near an obstacle it is leaving: the leg it is on is checked from
    // a voxel and a half ahead of it (a path of one straight leg must be checked too: a wall mapped
    // since may stand across it).
    Vec3 a = from;
    if (k == path_i_) {
      const Vec3 leg = path_[k] - from;
      const double skip = 1.5 * config_.voxel_size_m;
      if (leg.norm() <= skip) {
        from = path_[k];
        continue;
      }
      a = from + leg.normalized() * skip;
    }
    if (!map_->SegmentFlyable(a, path_[k])) return false;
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
  double v = std::min(speed_mps, std::sqrt(2.0 * config_.braking_mps2 * remaining));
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

void CoveragePlanner::KeepSeparation(sim::PlannerOutput& out) {
  if (!out.setpoint || phase_ == Phase::kWait || phase_ == Phase::kTakeoff) {
    separation_.Reset();
    return;
  }
  const bool velocity_mode = out.setpoint->position_m.norm() < 0.01;
  const Vec3 heading = velocity_mode ? out.setpoint->velocity_mps : Vec3(out.setpoint->position_m - position_m_);
  const double yaw = out.setpoint->yaw_rad;
  std::vector<search::Neighbour> neighbours;
  for (const auto& [name, o] : others_) {
    const auto it = roster_index_of_.find(name);
    if (it != roster_index_of_.end()) neighbours.push_back({it->second, o.position_m, o.velocity_mps, o.heard_s});
  }
  const search::SeparationAction action =
      separation_.Decide(now_s_, position_m_, heading, roster_index_, neighbours,
                         [&](const Vec3& a, const Vec3& b) { return map_->SegmentFlyable(a, b); });
  if (action.kind == search::SeparationAction::Kind::kBackAway) {
    sim::Setpoint s;
    s.position_m = Vec3::Zero();
    s.velocity_mps = action.velocity_mps;
    s.yaw_rad = yaw;
    out.setpoint = s;
  } else if (action.kind == search::SeparationAction::Kind::kHold) {
    Hold(out);
    out.setpoint->yaw_rad = yaw;
  }
}

void CoveragePlanner::Hold(sim::PlannerOutput& out) {
  if (!hold_m_ || (*hold_m_ - position_m_).norm() > 1.0) hold_m_ = position_m_;
  held_ = true;
  out.setpoint = sim::Setpoint::HoldAt(*hold_m_, yaw_rad_);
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
