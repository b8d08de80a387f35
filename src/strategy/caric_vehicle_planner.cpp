#include "strategy/caric_vehicle_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "map/box_axes.h"
#include "search/astar.h"
#include "search/layer_search.h"
#include "search/priority.h"
#include "search/spiral.h"
#include "strategy/caric_protocol.h"

namespace si::strategy {
namespace {

using map::VoxelIndex;
using map::VoxelMap;

constexpr double kArrive_m = 0.7;         // the goal is reached within this
constexpr double kPassWaypoint_m = 1.2;   // an intermediate waypoint is passed within this
constexpr double kHeardRecently_s = 1.0;  // a node heard this recently is taken to be in line of sight
constexpr double kIntentValid_s = 2.0;    // others' intents older than this are ignored
constexpr double kDoneRepeat_s = 1.0;
constexpr double kWaitTeamRetry_s = 30.0;
constexpr int kColumnRetryEvery = 4;  // undelivered command: back to the waiting column every 4th retry

double WrapAngle(double a) { return std::remainder(a, 2.0 * kPi); }

std::int64_t AckValue(const msg::TeamCommand& c) {
  return static_cast<std::int64_t>(c.kind) * 1000 + static_cast<std::int64_t>(c.box);
}

// A layer a vehicle can fly: some voxel centre a voxel above the ground voxels.
bool LayerFlyable(const map::Submap& sub, int layer, const CaricConfig& config) {
  for (const VoxelIndex& v : sub.VoxelsInLayer(layer)) {
    if (sub.map().CenterOf(v).z() >= config.map.ground_clearance_m + config.map.voxel_size_m) return true;
  }
  return false;
}

// One layer in every `stride` of [begin, end), starting at the first flyable one.
std::vector<int> StrideLayers(const map::Submap& sub, int begin, int end, int stride, const CaricConfig& config) {
  while (begin < end && !LayerFlyable(sub, begin, config)) ++begin;
  std::vector<int> layers;
  for (int l = begin; l < end; l += stride) layers.push_back(l);
  return layers;
}

}  // namespace

GimbalAim AimAt(const Vec3& from_W, const Vec3& target_W, double body_yaw_rad, const CaricConfig& config) {
  const Vec3 d = target_W - from_W;
  const double horizontal = std::hypot(d.x(), d.y());
  GimbalAim aim;
  aim.world_yaw_rad = horizontal > 1e-6 ? std::atan2(d.y(), d.x()) : body_yaw_rad;
  aim.gimbal_yaw_rad = std::clamp(WrapAngle(aim.world_yaw_rad - body_yaw_rad), -config.gimbal_yaw_limit_rad,
                                  config.gimbal_yaw_limit_rad);
  aim.pitch_rad =
      std::clamp(std::atan2(-d.z(), horizontal), -config.gimbal_pitch_limit_rad, config.gimbal_pitch_limit_rad);
  return aim;
}

bool AimReached(const GimbalAim& aim, double body_yaw_rad, const sim::GimbalState& gimbal, const CaricConfig& config) {
  const double yaw_error = std::abs(WrapAngle(body_yaw_rad + gimbal.yaw_rad - aim.world_yaw_rad));
  const double pitch_error = std::abs(gimbal.pitch_rad - aim.pitch_rad);
  return yaw_error < config.gimbal_aim_tolerance_rad && pitch_error < config.gimbal_aim_tolerance_rad;
}

CaricVehiclePlanner::CaricVehiclePlanner(const CaricConfig& config, std::string name, sim::NodeRole role)
    : config_(config), name_(std::move(name)), role_(role) {
  search::SeparationConfig separation;
  separation.separation_m = config.separation_m > 0 ? config.separation_m : 1.0;
  separation.heard_within_s = kIntentValid_s;
  separation.hold_only_toward = true;
  separation_ = search::SeparationKeeper(separation);
}

void CaricVehiclePlanner::KeepSeparation(sim::PlannerOutput& out) {
  if (config_.separation_m <= 0 || !out.setpoint || phase_ == Phase::kWaitAssignment) return;
  // Rank = position in the order of search::HasPriority (explorers, then names): how many outrank it.
  const auto vehicle_rank = [](const std::string& n, sim::NodeRole role) {
    return search::VehicleRank{
        role == sim::NodeRole::kPhotographer ? search::VehicleRole::kPhotographer : search::VehicleRole::kExplorer, n};
  };
  const auto rank_of = [&](const std::string& n) {
    const auto r = roles_.find(n);
    const search::VehicleRank me = vehicle_rank(n, r != roles_.end() ? r->second : sim::NodeRole::kExplorer);
    std::size_t rank = 0;
    for (const auto& [other, role] : roles_) {
      if (role != sim::NodeRole::kGcs && search::HasPriority(vehicle_rank(other, role), me)) ++rank;
    }
    return rank;
  };
  std::vector<search::Neighbour> neighbours;
  for (const auto& [other, o] : others_) {
    if (roles_.contains(other)) neighbours.push_back({rank_of(other), o.position_m, o.velocity_mps, o.heard_s});
  }
  const bool velocity_mode = out.setpoint->position_m.norm() < 0.01 && out.setpoint->velocity_mps.norm() > 0.0;
  const Vec3 heading = velocity_mode ? out.setpoint->velocity_mps : Vec3(out.setpoint->position_m - position_m_);
  // Backing away only where this vehicle's own lidar keeps the map fresh (an explorer's, clear of
  // occupied voxels by one voxel); a photographer's map lags behind its explorer's, and a photographer
  // that backed into a part not mapped yet was lost (random:13): it holds instead.
  const auto flyable = [&](const Vec3& a, const Vec3& b) {
    if (!maps_ || !IsExplorer() || Blind()) return false;
    const VoxelMap& gm = maps_->global();
    for (int k = 0; k <= 4; ++k) {
      const VoxelIndex v = gm.IndexOf(a + (b - a) * (k / 4.0));
      if (!gm.IsFree(v)) return false;
      for (const VoxelIndex& dv : map::AllNeighbours()) {
        if (gm.Contains(v + dv) && gm.IsOccupied(v + dv)) return false;
      }
    }
    return true;
  };
  const search::SeparationAction action =
      separation_.Decide(now_s_, position_m_, heading, rank_of(name_), neighbours, flyable);
  if (action.kind == search::SeparationAction::Kind::kKeep) {
    separation_hold_m_.reset();
    return;
  }
  sim::Setpoint s;
  s.yaw_rad = out.setpoint->yaw_rad;
  if (action.kind == search::SeparationAction::Kind::kBackAway) {
    separation_hold_m_.reset();
    s.velocity_mps = action.velocity_mps;
  } else {
    if (!separation_hold_m_) separation_hold_m_ = position_m_;
    s.position_m = *separation_hold_m_;
  }
  out.setpoint = s;
}

bool CaricVehiclePlanner::RequiresSeen(const VoxelMap& m) const {
  return config_.fly_seen_free_only && (!IsExplorer() || Blind()) && maps_ && &m != &maps_->global();
}

bool CaricVehiclePlanner::Blind() const {
  return IsExplorer() && config_.fly_seen_free_only && now_s_ - last_scan_s_ > config_.lidar_silent_after_s;
}

bool CaricVehiclePlanner::Passable(const VoxelMap& m, const VoxelIndex& v) const {
  return m.IsFree(v) && (!RequiresSeen(m) || m.IsSeen(v));
}

search::GridView CaricVehiclePlanner::View(const VoxelMap& m) const {
  const VoxelIndex max{m.dims().x - 1, m.dims().y - 1, m.dims().z - 1};
  if (RequiresSeen(m)) {
    return search::GridView{search::IndexBox{VoxelIndex{0, 0, 0}, max},
                            [&m](const VoxelIndex& v) { return m.IsOccupied(v) || !m.IsSeen(v); }};
  }
  return search::GridView{search::IndexBox{VoxelIndex{0, 0, 0}, max},
                          [&m](const VoxelIndex& v) { return m.IsOccupied(v); }};
}

std::vector<VoxelIndex> CaricVehiclePlanner::Obstacles(const VoxelMap& m,
                                                       const std::vector<std::string>& ignore) const {
  std::vector<VoxelIndex> out;
  for (const auto& [name, o] : others_) {
    if (now_s_ - o.heard_s > kIntentValid_s) continue;
    if (std::find(ignore.begin(), ignore.end(), name) != ignore.end()) continue;
    out.push_back(m.IndexOf(o.position_m));
    if (o.has_intent) {
      out.push_back(m.IndexOf(o.current_m));
      out.push_back(m.IndexOf(o.next_m));
    }
  }
  return out;
}

std::vector<Vec3> CaricVehiclePlanner::OtherPositions() const {
  std::vector<Vec3> out;
  for (const auto& [name, o] : others_) {
    if (now_s_ - o.heard_s > 5.0) continue;
    out.push_back(o.position_m);
  }
  return out;
}

bool CaricVehiclePlanner::SilentSince(const std::string& name, double since_s, double timeout_s) const {
  const auto it = others_.find(name);
  const double heard_s = it == others_.end() ? -1e18 : it->second.heard_s;
  return now_s_ - std::max({heard_s, since_s, assigned_s_}) > timeout_s;
}

const CaricVehiclePlanner::Other* CaricVehiclePlanner::Leader() const {
  if (!team_) return nullptr;
  const auto it = others_.find(team_->team.leader);
  return it == others_.end() ? nullptr : &it->second;
}

void CaricVehiclePlanner::SetPath(const VoxelMap& m, const std::vector<VoxelIndex>& voxels) {
  path_.clear();
  path_voxels_.clear();
  // The first voxel is where the vehicle is.
  for (std::size_t i = 1; i < voxels.size(); ++i) {
    path_.push_back(m.CenterOf(voxels[i]));
    path_voxels_.push_back(voxels[i]);
  }
}

bool CaricVehiclePlanner::PlanTo(const Vec3& target_W, std::uint16_t map_id, int max_expansions,
                                 const std::vector<std::string>& ignore) {
  last_plan_s_ = now_s_;
  path_.clear();
  path_voxels_.clear();
  mark_path_visited_ = false;
  // `seen_guard`: a submap whose unseen voxels also block a global-map search inside it.
  const auto try_map = [&](std::uint16_t id, bool inflate, const VoxelMap* seen_guard) -> bool {
    search::AStarConfig astar = config_.astar;
    // A goal that is only reachable close to the structure would make the clearance search expand its
    // whole budget each replan; it gets a share of it, then the plain search runs.
    astar.max_expansions =
        inflate ? std::max(1, static_cast<int>(config_.clearance_search_share * max_expansions)) : max_expansions;
    const VoxelMap& m = maps_->map(id);
    VoxelIndex start = m.IndexOf(position_m_);
    const VoxelIndex goal = m.IndexOf(target_W);
    if (!m.Contains(start) || !m.Contains(goal)) return false;
    search::GridView view = View(m);
    if (inflate) {
      // Travel between boxes keeps a voxel of clearance from the structure (not at the ends).
      const VoxelIndex from = start;
      view.blocked = [&m, goal, from](const VoxelIndex& v) {
        if (m.IsOccupied(v)) return true;
        if (v == goal || v == from) return false;
        for (const VoxelIndex& d : map::FaceNeighbours()) {
          const VoxelIndex n = v + d;
          if (m.Contains(n) && m.IsOccupied(n) && m.CenterOf(n).z() > 0.0) return true;
        }
        return false;
      };
    }
    const std::vector<VoxelIndex> obstacles = Obstacles(m, ignore);
    if (!Passable(m, start)) {
      // Mapped into an occupied voxel (noise near a surface): start from the nearest free neighbour.
      double best = 1e18;
      bool found = false;
      for (const VoxelIndex& d : map::AllNeighbours()) {
        const VoxelIndex n = start + d;
        if (!Passable(m, n)) continue;
        const double dist = (m.CenterOf(n) - position_m_).norm();
        if (dist < best) {
          best = dist;
          start = n;
          found = true;
        }
      }
      if (!found) return false;
    }
    if (seen_guard != nullptr) {
      // The global voxels whose centre lies in an unseen voxel of the submap are blocked too (not the
      // ends: the start is where the vehicle is, the goal was chosen seen).
      view.blocked = [&m, seen_guard, goal, from = start, inner = std::move(view.blocked)](const VoxelIndex& v) {
        if (inner(v)) return true;
        if (v == goal || v == from) return false;
        const VoxelIndex s = seen_guard->IndexOf(m.CenterOf(v));
        return seen_guard->Contains(s) && !seen_guard->IsSeen(s);
      };
    }
    const search::AStarResult r = search::FindPath(view, start, goal, obstacles, astar);
    if (r.status != search::SearchStatus::kFound) return false;
    std::vector<VoxelIndex> voxels = r.path;
    if (voxels.front() != m.IndexOf(position_m_)) voxels.insert(voxels.begin(), m.IndexOf(position_m_));
    SetPath(m, voxels);
    if (path_.empty()) {
      path_.push_back(m.CenterOf(goal));
      path_voxels_.push_back(goal);
    }
    path_map_ = id;
    return true;
  };
  const VoxelMap* seen_guard = nullptr;
  if (map_id != map::kGlobalMapId && map_id < maps_->MapCount()) {
    if (try_map(map_id, false, nullptr)) return true;
    // Limited to seen voxels in this submap: so is the way round on the global map, inside it.
    if (RequiresSeen(maps_->map(map_id))) seen_guard = &maps_->map(map_id);
  }
  // Blind, only the way home may cross the global map.
  if (Blind() && phase_ != Phase::kReturnHome) return false;
  // Travel between boxes keeps a voxel of clearance when it can.
  return try_map(map::kGlobalMapId, true, seen_guard) || try_map(map::kGlobalMapId, false, seen_guard);
}

void CaricVehiclePlanner::StartAiming(const VoxelMap& m, const VoxelIndex& v, double time_s) {
  aim_targets_.clear();
  aim_index_ = 0;
  aim_start_s_ = time_s;
  aim_position_m_ = position_m_;
  for (const VoxelIndex& d : map::FaceNeighbours()) {
    const VoxelIndex n = v + d;
    if (!m.Contains(n) || !m.IsOccupied(n)) continue;
    const Vec3 c = m.CenterOf(n);
    if (c.z() < config_.map.ground_clearance_m) continue;  // the ground
    aim_targets_.push_back(c);
  }
}

bool CaricVehiclePlanner::StepLayerTask(LayerTask& task, const sim::Observation& obs) {
  map::Submap& sub = maps_->submap(task.map_id);
  VoxelMap& m = sub.map();
  const search::GridView view = View(m);
  while (task.layer_index < task.layers.size()) {
    const int layer = task.layers[task.layer_index];
    VoxelIndex v = m.IndexOf(position_m_);
    if (!path_voxels_.empty() && path_map_ == task.map_id) v = path_voxels_.back();
    const std::vector<VoxelIndex> obstacles = Obstacles(m);
    if (!m.Contains(v) || v.z != layer || !Passable(m, v)) {
      // Get into the layer first: the free voxels of the layer ring by ring around our x, y.
      if (task.enter_attempts >= 3) {
        ++task.layer_index;
        task.enter_attempts = 0;
        continue;
      }
      ++task.enter_attempts;
      const int cx = std::clamp(v.x, 0, m.dims().x - 1);
      const int cy = std::clamp(v.y, 0, m.dims().y - 1);
      const std::vector<VoxelIndex> ring = search::RingOrder(view.bounds, layer, cx, cy, -1);
      int tries = 0;
      for (const VoxelIndex& c : ring) {
        if (!Passable(m, c)) continue;
        if (std::find(obstacles.begin(), obstacles.end(), c) != obstacles.end()) continue;
        if (++tries > 12) break;
        if (PlanTo(m.CenterOf(c), task.map_id, config_.transfer_max_expansions, {})) return true;
      }
      continue;  // counted: the loop tries this layer again at once, and skips it after three rounds
    }
    task.enter_attempts = 0;
    const bool fresh = !m.IsVisited(v);
    m.MarkVisited(v);
    if (task.aim && fresh) {
      StartAiming(m, v, obs.time_s);
      if (!aim_targets_.empty()) return true;
    }
    const bool seen_only = RequiresSeen(m);
    const auto interesting = [&m, seen_only](const VoxelIndex& u) {
      return m.IsInteresting(u) && !m.IsVisited(u) && (!seen_only || m.IsSeen(u));
    };
    search::LayerSearchResult r = search::NearestInLayer(view, v, layer, interesting, obstacles, config_.layer_search);
    if (r.status != search::LayerSearchStatus::kFound && task.boundary_when_empty) {
      bool any_occupied = false;
      for (const VoxelIndex& u : sub.VoxelsInLayer(layer)) {
        if (m.IsOccupied(u) && m.CenterOf(u).z() >= config_.map.ground_clearance_m) {
          any_occupied = true;
          break;
        }
      }
      if (!any_occupied) {
        const auto unvisited = [&m, seen_only](const VoxelIndex& u) {
          return !m.IsVisited(u) && (!seen_only || m.IsSeen(u));
        };
        r = search::NearestOnLayerBoundary(view, v, layer, unvisited, obstacles, config_.layer_search);
      }
    }
    if (r.status == search::LayerSearchStatus::kFound && r.path.size() >= 2) {
      SetPath(m, r.path);
      path_map_ = task.map_id;
      mark_path_visited_ = !task.aim;
      last_plan_s_ = now_s_;
      return true;
    }
    ++task.layer_index;
  }
  return false;
}

void CaricVehiclePlanner::OnAssignment(const TaskAssignment& assignment, const sim::Observation& obs) {
  if (team_) return;
  for (const TaskArea& t : assignment.areas) {
    if (t.team.leader == name_) team_ = t;
    for (std::size_t i = 0; i < t.team.photographers.size(); ++i) {
      if (t.team.photographers[i] == name_) {
        team_ = t;
        member_index_ = i;
      }
    }
  }
  assigned_s_ = obs.time_s;
  maps_ = std::make_unique<map::MapSet>(config_.map);
  if (!team_) {
    StartReturnHome();
    return;
  }
  for (const TaskBox& b : team_->boxes) {
    // The axis flown is the one the GCS sent: a split part's longest side may be another.
    const int axis = static_cast<int>(b.axis);
    const bool reversed = (b.entry_m - b.box.center_m).dot(b.box.R_world_box.col(axis)) > 0.0;
    maps_->AddSubmap(b.box, axis, reversed);
  }
  if (team_->boxes.empty()) {
    StartReturnHome();
    return;
  }
  StartTransfer(0, obs);
}

void CaricVehiclePlanner::StartTransfer(std::size_t box, const sim::Observation& obs) {
  moving_on_ = false;
  box_ = box;
  phase_ = Phase::kTransfer;
  phase_since_s_ = obs.time_s;
  has_entry_ = false;
  region_ = 0;
  path_.clear();
  path_voxels_.clear();
}

void CaricVehiclePlanner::StartReturnHome() {
  // Vehicles that started close together would hover close together: stack their homes, one voxel
  // per vehicle that comes earlier in the roster and started within a voxel (horizontally).
  int below = 0;
  for (const auto& [other, start] : starts_) {
    const auto rank = [&](const std::string& n) {
      for (std::size_t i = 0; i < roster_.size(); ++i) {
        if (roster_[i] == n) return i;
      }
      return roster_.size();
    };
    if (rank(other) < rank(name_) && (start - start_m_).head<2>().norm() < config_.map.voxel_size_m) ++below;
  }
  home_m_ = start_m_ + Vec3(0, 0, config_.home_height_m + config_.map.voxel_size_m * below);
  moving_on_ = false;
  phase_ = Phase::kReturnHome;
  phase_since_s_ = now_s_;
  home_attempts_ = 0;
  path_.clear();
  path_voxels_.clear();
}

void CaricVehiclePlanner::Command(const std::string& member, msg::TeamCommand command) { pending_[member] = command; }

std::vector<map::LayerRange> CaricVehiclePlanner::TeamRegions(std::uint16_t map_id) const {
  const map::Submap& sub = maps_->submap(map_id);
  const int photographers = static_cast<int>(team_->team.photographers.size());
  if (config_.region_split == RegionSplit::kEqual)
    return sub.Regions(1 + photographers, config_.explorer_region_weight);
  // Photographer k starts once the explorer has mapped k + 1 bottom layers; the explorer after all of
  // them (or at once when alone). Only the box geometry goes in, so every member computes the same.
  std::vector<int> delays;
  for (int k = 0; k < photographers; ++k) delays.push_back(k + 1);
  delays.push_back(photographers);
  int first = 0;
  while (first < sub.LayerCount() && !LayerFlyable(sub, first, config_)) ++first;
  return map::SplitLayersByStartDelay(sub.LayerCount(), first, config_.layer_stride, delays);
}

void CaricVehiclePlanner::StartInspecting(std::uint16_t map_id, const map::LayerRange& region) {
  task_ = LayerTask{};
  task_.map_id = map_id;
  task_.layers = StrideLayers(maps_->submap(map_id), region.begin, region.end, config_.layer_stride, config_);
  task_.aim = true;
  phase_ = Phase::kInspect;
  phase_since_s_ = now_s_;
}

void CaricVehiclePlanner::StartRegionWork(const sim::Observation& obs) {
  const std::uint16_t id = static_cast<std::uint16_t>(box_ + 1);
  const map::Submap& sub = maps_->submap(id);
  const std::size_t team_size = 1 + team_->team.photographers.size();
  const std::vector<map::LayerRange> regions = TeamRegions(id);
  phase_since_s_ = obs.time_s;
  task_ = LayerTask{};
  task_.map_id = id;
  // A lost photographer's region is not handed out: the explorer inspects it after its own.
  while (IsExplorer() && region_ + 1 < team_size && lost_.contains(team_->team.photographers[region_])) {
    taken_over_.insert({team_->team.photographers[region_], box_});
    takeover_.push_back(regions[region_]);
    ++region_;
  }
  if (IsExplorer() && region_ + 1 < team_size) {
    phase_ = Phase::kExploreRegion;
    const map::LayerRange r = regions[region_];
    const std::vector<int> layers = StrideLayers(sub, r.begin, r.end, r.size() + 1, config_);
    if (!layers.empty()) task_.layers = {layers.front()};
    task_.aim = false;
    task_.boundary_when_empty = true;
    return;
  }
  StartInspecting(id, IsExplorer() ? regions.back() : regions[member_index_]);
}

VoxelIndex CaricVehiclePlanner::EntryColumnTarget(std::uint16_t map_id, const Vec3& position) const {
  const VoxelMap& m = maps_->map(map_id);
  const VoxelIndex entry = m.IndexOf(entry_m_);
  const VoxelIndex me = m.IndexOf(position);
  const int from_z = std::clamp(me.z, 0, m.dims().z - 1);
  const std::optional<VoxelIndex> v = search::NearestFreeInColumn(View(m), entry.x, entry.y, from_z, Obstacles(m));
  return v ? *v : entry;
}

void CaricVehiclePlanner::HandleMessage(const sim::Message& msg, const sim::Observation& obs, sim::PlannerOutput& out) {
  if (const auto* a = msg.payload.As<TaskAssignment>()) {
    out.outbox.push_back(sim::Message{"", msg.from, msg::StatusFlag{kFlagAssignmentAck, 0}});
    OnAssignment(*a, obs);
    return;
  }
  if (const auto* rr = msg.payload.As<msg::RosterReport>()) {
    starts_[msg.from] = rr->start_m;
    return;
  }
  if (const auto* p = msg.payload.As<msg::PositionReport>()) {
    lost_.erase(msg.from);  // heard again: it was out of sight, not lost
    Other& o = others_[msg.from];
    o.position_m = p->position_m;
    o.velocity_mps = p->velocity_mps;
    o.heard_s = obs.time_s;
    return;
  }
  if (const auto* i = msg.payload.As<msg::MotionIntent>()) {
    Other& o = others_[msg.from];
    o.current_m = i->current_m;
    o.next_m = i->next_m;
    o.has_intent = true;
    o.heard_s = obs.time_s;
    return;
  }
  if (const auto* f = msg.payload.As<msg::StatusFlag>()) {
    if (!IsExplorer()) return;
    if (f->code == kFlagCommandAck) {
      const auto it = pending_.find(msg.from);
      if (it != pending_.end() && AckValue(it->second) == f->value) {
        acked_.push_back(msg.from + ":" + std::to_string(f->value));
        pending_.erase(it);
      }
    } else if (f->code == kFlagRegionDone) {
      done_[msg.from] = f->value;
    }
    return;
  }
  if (const auto* a = msg.payload.As<map::MapUpdateAck>()) {
    if (IsExplorer() && a->through_entry <= share_.LogSize()) share_.Acknowledge(msg.from, a->through_entry);
    return;
  }
  if (const auto* u = msg.payload.As<map::MapUpdate>()) {
    if (IsExplorer() || !maps_ || !team_ || msg.from != team_->team.leader) return;
    // Cumulative from what the follower acknowledged: applied whole, it brings the follower to its end.
    if (u->Apply(*maps_) && u->begin_entry <= map_acknowledged_ && u->end_entry > map_acknowledged_) {
      map_acknowledged_ = u->end_entry;
    }
    return;
  }
  if (const auto* c = msg.payload.As<msg::TeamCommand>()) {
    if (IsExplorer() || !team_ || msg.from != team_->team.leader) return;
    out.outbox.push_back(sim::Message{"", msg.from, msg::StatusFlag{kFlagCommandAck, AckValue(*c)}});
    if (phase_ == Phase::kReturnHome || phase_ == Phase::kHome) return;
    switch (c->kind) {
      case msg::TeamCommand::Kind::kFollow:
        break;
      case msg::TeamCommand::Kind::kWaitAtEntry:
        if (c->box == box_ && phase_ == Phase::kTransfer) {
          entry_m_ = c->entry_m;
          has_entry_ = true;
          phase_ = Phase::kWaitAtEntry;
          phase_since_s_ = obs.time_s;
          path_.clear();
          path_voxels_.clear();
        }
        break;
      case msg::TeamCommand::Kind::kInspectRegion:
        if (c->box == box_ && (phase_ == Phase::kWaitAtEntry || phase_ == Phase::kTransfer)) {
          entry_m_ = c->entry_m;
          has_entry_ = true;
          path_.clear();
          path_voxels_.clear();
          StartRegionWork(obs);
          if (c->layer_end > c->layer_begin) {
            task_.layers =
                StrideLayers(maps_->submap(task_.map_id), c->layer_begin, c->layer_end, config_.layer_stride, config_);
          }
        }
        break;
      case msg::TeamCommand::Kind::kNextBox:
        if (c->box > box_ && c->box < team_->boxes.size()) StartTransfer(c->box, obs);
        break;
      case msg::TeamCommand::Kind::kReturnHome:
        StartReturnHome();
        break;
    }
  }
}

void CaricVehiclePlanner::RetryDelivery(const std::string& member) {
  // seed-strategy.md section 5: first fly into line of sight of the waiting photographer (the free
  // voxel of the waiting column nearest to us); if that fails or does not help, step to the adjacent
  // free voxels in turn, retrying the command from each; every few steps try the column again.
  const std::uint16_t box_map = static_cast<std::uint16_t>(box_ + 1);
  const VoxelMap& m = maps_->map(box_map);
  const int attempt = deliver_attempts_++;
  last_plan_s_ = now_s_;
  if (attempt % kColumnRetryEvery == 0) {
    const VoxelIndex target = EntryColumnTarget(box_map, position_m_);
    if (m.IndexOf(position_m_) != target &&
        PlanTo(m.CenterOf(target), box_map, config_.transfer_max_expansions, {member}))
      return;
  }
  const VoxelIndex here = m.IndexOf(position_m_);
  const std::vector<VoxelIndex> obstacles = Obstacles(m);
  const auto& neighbours = map::AllNeighbours();
  for (std::size_t k = 0; k < neighbours.size(); ++k) {
    // A different neighbour each attempt, in a fixed order.
    const VoxelIndex n = here + neighbours[(static_cast<std::size_t>(attempt) * 7 + k) % neighbours.size()];
    if (!Passable(m, n) || m.CenterOf(n).z() < config_.map.ground_clearance_m + config_.map.voxel_size_m) continue;
    if (std::find(obstacles.begin(), obstacles.end(), n) != obstacles.end()) continue;
    if (PlanTo(m.CenterOf(n), box_map, config_.transfer_max_expansions, {})) return;
  }
}

void CaricVehiclePlanner::Decide(const sim::Observation& obs, sim::PlannerOutput& out) {
  if (!team_ || !maps_) return;
  const bool idle = PathDone() && aim_targets_.empty();
  const std::uint16_t box_map = static_cast<std::uint16_t>(box_ + 1);

  // Lost teammates (issue 7): an explorer inspects the region of a photographer it cannot reach with a
  // command or stops hearing while it waits (kDeliverCommand, kWaitTeam); a photographer whose explorer
  // stays silent finishes the region it is inspecting (its map stays valid) and flies home. Silence
  // counts only from when the vehicle began to wait: while busy elsewhere it cannot expect to hear.
  if (!IsExplorer() && (phase_ == Phase::kTransfer || phase_ == Phase::kWaitAtEntry || phase_ == Phase::kWaitTeam) &&
      SilentSince(team_->team.leader, std::max(phase_since_s_, wait_began_s_), config_.leader_lost_after_s)) {
    StartReturnHome();
  }

  // Leave for home in time (captures count only once they reach the GCS).
  if (phase_ != Phase::kReturnHome && phase_ != Phase::kHome && obs.time_limit_s > 0 && obs.mission_time_s > 0) {
    const double eta_s = 1.5 * (position_m_ - home_m_).norm() / config_.cruise_speed_mps;
    if (obs.time_limit_s - obs.mission_time_s < eta_s + config_.return_home_margin_s) StartReturnHome();
  }

  switch (phase_) {
    case Phase::kWaitAssignment:
    case Phase::kHome:
      return;
    case Phase::kTransfer: {
      if (IsExplorer()) {
        const VoxelMap& sm = maps_->map(box_map);
        if (has_entry_ && (position_m_ - entry_m_).norm() < config_.map.voxel_size_m) {
          for (const std::string& member : team_->team.photographers) {
            msg::TeamCommand c;
            c.kind = msg::TeamCommand::Kind::kWaitAtEntry;
            c.box = static_cast<std::uint32_t>(box_);
            c.entry_m = entry_m_;
            Command(member, c);
          }
          path_.clear();
          path_voxels_.clear();
          StartRegionWork(obs);
          return;
        }
        const bool entry_bad = has_entry_ && (sm.IsOccupied(sm.IndexOf(entry_m_)) ||
                                              maps_->global().IsOccupied(maps_->global().IndexOf(entry_m_)));
        if (now_s_ - last_plan_s_ < config_.replan_period_s) return;
        if (!idle && !entry_bad && now_s_ - last_plan_s_ < 2.0) return;
        last_plan_s_ = now_s_;
        // (Re)select the entry voxel: spiral candidates, layer by layer, the first reachable one.
        const search::GridView view = View(sm);
        const VoxelIndex me = sm.IndexOf(position_m_);
        int tries = 0;
        for (int layer = 0, usable = 0; layer < sm.dims().z && usable < config_.entry_max_layers; ++layer) {
          bool layer_usable = false;
          for (const VoxelIndex& c : search::EntryCandidates(view.bounds, layer, me, config_.entry_order)) {
            if (sm.IsOccupied(c)) continue;
            const Vec3 w = sm.CenterOf(c);
            // Not at ground level (a voxel above the ground voxels at least).
            if (w.z() < config_.map.ground_clearance_m + config_.map.voxel_size_m) continue;
            layer_usable = true;
            if (maps_->global().IsOccupied(maps_->global().IndexOf(w))) continue;
            if (++tries > 4) break;
            if (PlanTo(w, map::kGlobalMapId, config_.transfer_max_expansions, {})) {
              entry_m_ = w;
              has_entry_ = true;
              return;
            }
          }
          if (layer_usable) ++usable;
          if (tries > 4) break;
        }
        return;
      }
      // Photographer: trail the explorer.
      const Other* leader = Leader();
      if (leader == nullptr) return;
      const double gap = (leader->position_m - position_m_).norm();
      // Each follower one voxel further back than the previous one, so that they do not bunch up.
      const int follow_voxels = config_.follow_distance_voxels + static_cast<int>(member_index_);
      const double follow_m = follow_voxels * config_.map.voxel_size_m;
      if (gap < follow_m || map_acknowledged_ == 0) {
        if (!path_.empty()) hold_m_ = position_m_;
        path_.clear();
        path_voxels_.clear();
        return;
      }
      // At most one plan per replan period, moving or not: a leader just beyond the follow distance
      // gives a path that the follow distance cuts to nothing, and the follower waits.
      if (now_s_ - last_plan_s_ < (idle ? config_.replan_period_s : 1.0)) return;
      if (PlanTo(leader->position_m, map::kGlobalMapId, config_.transfer_max_expansions, {team_->team.leader})) {
        // Stop short of the leader.
        const std::size_t keep = path_.size() > static_cast<std::size_t>(follow_voxels)
                                     ? path_.size() - static_cast<std::size_t>(follow_voxels)
                                     : 0;
        path_.resize(keep);
        path_voxels_.resize(keep);
      }
      return;
    }
    case Phase::kWaitAtEntry:
    case Phase::kWaitTeam: {
      if (!IsExplorer() && phase_ == Phase::kWaitTeam && now_s_ - last_done_sent_s_ >= kDoneRepeat_s) {
        last_done_sent_s_ = now_s_;
        out.outbox.push_back(
            sim::Message{"", team_->team.leader, msg::StatusFlag{kFlagRegionDone, static_cast<std::int64_t>(box_)}});
      }
      if (IsExplorer() && moving_on_) {
        // The team's next-box (or home) command must reach every photographer before the explorer
        // leaves: out of sight it would never hear it. Retry as for a region command, then give up.
        std::string undelivered;
        for (const std::string& member : team_->team.photographers) {
          if (pending_.contains(member) && !lost_.contains(member)) undelivered = member;
        }
        if (undelivered.empty() || now_s_ - phase_since_s_ > config_.command_give_up_s) {
          moving_on_ = false;
          if (box_ + 1 >= team_->boxes.size()) {
            StartReturnHome();
          } else {
            StartTransfer(box_ + 1, obs);
          }
          return;
        }
        if (idle && now_s_ - last_plan_s_ >= config_.command_retry_period_s) RetryDelivery(undelivered);
        return;
      }
      if (IsExplorer()) {
        bool all = true;
        for (const std::string& member : team_->team.photographers) {
          if (SilentSince(member, wait_began_s_, config_.teammate_lost_after_s)) lost_.insert(member);
          if (lost_.contains(member)) continue;
          const auto it = done_.find(member);
          if (pending_.contains(member) || it == done_.end() || it->second != static_cast<std::int64_t>(box_))
            all = false;
        }
        // A photographer lost after it was commanded: its region of this box is the explorer's now.
        for (const std::string& member : team_->team.photographers) {
          const auto it = done_.find(member);
          const bool finished = it != done_.end() && it->second == static_cast<std::int64_t>(box_);
          if (!lost_.contains(member) || finished || taken_over_.contains({member, box_})) continue;
          taken_over_.insert({member, box_});
          std::size_t index = 0;
          while (team_->team.photographers[index] != member) ++index;
          StartInspecting(box_map, TeamRegions(box_map)[index]);
          return;
        }
        if (all) {
          const bool last = box_ + 1 >= team_->boxes.size();
          for (const std::string& member : team_->team.photographers) {
            msg::TeamCommand c;
            c.kind = last ? msg::TeamCommand::Kind::kReturnHome : msg::TeamCommand::Kind::kNextBox;
            c.box = static_cast<std::uint32_t>(last ? box_ : box_ + 1);
            Command(member, c);
          }
          moving_on_ = true;
          phase_since_s_ = now_s_;
          deliver_attempts_ = 0;
          last_plan_s_ = now_s_;
          return;
        }
        if (idle && now_s_ - phase_since_s_ > kWaitTeamRetry_s) {
          // Nobody heard: go to the entry voxel, in line of sight of the entry column.
          phase_since_s_ = now_s_;
          PlanTo(entry_m_, box_map, config_.transfer_max_expansions, {});
        }
        return;
      }
      if (idle && has_entry_ && now_s_ - last_plan_s_ > 2.0) {
        const VoxelMap& sm = maps_->map(box_map);
        const VoxelIndex target = EntryColumnTarget(box_map, position_m_);
        if (sm.IndexOf(position_m_) != target)
          PlanTo(sm.CenterOf(target), box_map, config_.transfer_max_expansions, {});
        last_plan_s_ = now_s_;
      }
      return;
    }
    case Phase::kExploreRegion:
    case Phase::kInspect: {
      if (!idle) return;
      if (StepLayerTask(task_, obs)) return;
      if (!aim_targets_.empty() || !path_.empty()) return;
      if (phase_ == Phase::kExploreRegion) {
        msg::TeamCommand c;
        c.kind = msg::TeamCommand::Kind::kInspectRegion;
        c.box = static_cast<std::uint32_t>(box_);
        const std::vector<map::LayerRange> regions = TeamRegions(box_map);
        c.layer_begin = regions[region_].begin;
        c.layer_end = regions[region_].end;
        c.entry_m = entry_m_;
        Command(team_->team.photographers[region_], c);
        phase_ = Phase::kDeliverCommand;
        phase_since_s_ = obs.time_s;
        deliver_attempts_ = 0;
        last_plan_s_ = now_s_;  // first wait a retry period where we are: the photographer may hear us
        return;
      }
      if (IsExplorer() && !takeover_.empty()) {
        const map::LayerRange r = takeover_.front();
        takeover_.erase(takeover_.begin());
        StartInspecting(box_map, r);
        return;
      }
      if (!IsExplorer() && SilentSince(team_->team.leader, -1e18, config_.leader_lost_after_s)) {
        StartReturnHome();  // no one to wait for: what was mapped is done
        return;
      }
      // Done with the region: wait in the entry column.
      phase_ = Phase::kWaitTeam;
      phase_since_s_ = obs.time_s;
      wait_began_s_ = obs.time_s;
      if (!IsExplorer()) {
        last_done_sent_s_ = -1e9;
      }
      const VoxelIndex target = EntryColumnTarget(box_map, position_m_);
      PlanTo(maps_->map(box_map).CenterOf(target), box_map, config_.transfer_max_expansions, {});
      return;
    }
    case Phase::kDeliverCommand: {
      const std::string& member = team_->team.photographers[region_];
      // Given up on and not heard since the command went out: lost (or out of reach for good).
      if (now_s_ - phase_since_s_ > config_.command_give_up_s &&
          SilentSince(member, phase_since_s_, config_.command_give_up_s))
        lost_.insert(member);
      if (lost_.contains(member)) {
        pending_.erase(member);
        taken_over_.insert({member, box_});
        takeover_.push_back(TeamRegions(box_map)[region_]);
        ++region_;
        path_.clear();
        path_voxels_.clear();
        StartRegionWork(obs);
        return;
      }
      const bool delivered = !pending_.contains(member);
      // Never wait forever on one command: after the give-up time the explorer goes on with the next
      // region; the command stays pending and goes out whenever the photographer is heard again.
      if (delivered || now_s_ - phase_since_s_ > config_.command_give_up_s) {
        ++region_;
        path_.clear();
        path_voxels_.clear();
        StartRegionWork(obs);
        return;
      }
      if (!idle || now_s_ - last_plan_s_ < config_.command_retry_period_s) return;
      RetryDelivery(member);
      return;
    }
    case Phase::kReturnHome: {
      if (!idle) return;
      if ((position_m_ - home_m_).norm() < kArrive_m * 2.0) {
        phase_ = Phase::kHome;
        return;
      }
      if (now_s_ - last_plan_s_ < 1.0) return;
      const double raise = IsExplorer() ? config_.explorer_home_raise_m : config_.photographer_home_raise_m;
      const Vec3 target = home_m_ + Vec3(0, 0, raise * home_attempts_);
      if (PlanTo(target, map::kGlobalMapId, config_.return_home_max_expansions, {})) {
        path_.back() = target;
      } else if (home_attempts_ < 5) {
        ++home_attempts_;
      } else {
        home_attempts_ = 0;  // no path on the map yet: keep trying (never fly blind)
      }
      return;
    }
  }
}

void CaricVehiclePlanner::MoveAndAim(const sim::Observation& obs, sim::PlannerOutput& out) {
  sim::Setpoint sp;
  sim::GimbalCommand g;
  g.mode = sim::GimbalCommand::Mode::kAngle;
  const double yaw = obs.state.yaw_rad;

  if (!aim_targets_.empty()) {
    const GimbalAim aim = AimAt(position_m_, aim_targets_[aim_index_], yaw, config_);
    if (AimReached(aim, yaw, obs.gimbal, config_)) ++aim_index_;
    if (aim_index_ >= aim_targets_.size() || obs.time_s - aim_start_s_ > config_.gimbal_visit_timeout_s) {
      aim_targets_.clear();
      hold_m_ = aim_position_m_;
      hold_yaw_rad_ = yaw;
    } else {
      sp.position_m = aim_position_m_;
      sp.yaw_rad = aim.world_yaw_rad;
      g.yaw = aim.gimbal_yaw_rad;
      g.pitch = aim.pitch_rad;
      out.setpoint = sp;
      out.gimbal = g;
      return;
    }
  }

  // Yield: the next waypoint is another vehicle's voxel.
  blocked_ = false;
  if (!path_.empty() && maps_) {
    const VoxelMap& gm = maps_->global();
    const VoxelIndex next = gm.IndexOf(path_.front());
    for (const auto& [other, o] : others_) {
      if (now_s_ - o.heard_s > kIntentValid_s) continue;
      if (team_ && phase_ == Phase::kTransfer && !IsExplorer() && other == team_->team.leader &&
          (o.position_m - path_.front()).norm() > 2.0)
        continue;
      const bool in_way = gm.IndexOf(o.position_m) == next ||
                          (o.has_intent && (gm.IndexOf(o.current_m) == next || gm.IndexOf(o.next_m) == next));
      if (!in_way) continue;
      const auto rank_of = [&](const std::string& n) {
        const auto r = roles_.find(n);
        const bool explorer = r == roles_.end() || r->second != sim::NodeRole::kPhotographer;
        return search::VehicleRank{explorer ? search::VehicleRole::kExplorer : search::VehicleRole::kPhotographer, n};
      };
      const bool they_rank =
          config_.yield_rule == YieldRule::kBlockAll || search::HasPriority(rank_of(other), rank_of(name_));
      if (they_rank || (o.position_m - position_m_).norm() < config_.map.voxel_size_m) blocked_ = true;
    }
    // Too close and heading toward a vehicle that ranks higher (role, then name; whatever the yield
    // rule, so that exactly one of two gives way): stop.
    for (const auto& [other, o] : others_) {
      if (now_s_ - o.heard_s > kIntentValid_s) continue;
      const Vec3 to_other = o.position_m - position_m_;
      if (to_other.norm() >= config_.map.voxel_size_m) continue;
      if ((path_.front() - position_m_).dot(to_other) <= 0.0) continue;
      const auto role_of = [&](const std::string& n) {
        const auto r = roles_.find(n);
        return r != roles_.end() && r->second == sim::NodeRole::kPhotographer ? search::VehicleRole::kPhotographer
                                                                              : search::VehicleRole::kExplorer;
      };
      if (search::HasPriority(search::VehicleRank{role_of(other), other}, search::VehicleRank{role_of(name_), name_}))
        blocked_ = true;
    }
  }
  // The map changed under the path (newly seen structure), or the path leaves what may be flown now
  // (the lidar fell silent): stop and replan.
  if (!path_.empty() && maps_ && path_map_ < maps_->MapCount()) {
    const VoxelMap& pm = maps_->map(path_map_);
    if (path_map_ == map::kGlobalMapId && Blind() && phase_ != Phase::kReturnHome) blocked_ = true;
    for (const VoxelIndex& v : path_voxels_) {
      if (pm.Contains(v) && !Passable(pm, v)) {
        blocked_ = true;
        break;
      }
    }
  }
  if (blocked_) {
    // Wait here (where the wait began) and replan around them soon.
    if (!path_.empty()) hold_m_ = position_m_;
    path_.clear();
    path_voxels_.clear();
    last_plan_s_ = now_s_ - config_.replan_period_s;
  }

  while (path_.size() > 1 && (path_.front() - position_m_).norm() < kPassWaypoint_m) {
    if (mark_path_visited_ && maps_ && path_map_ < maps_->MapCount())
      maps_->map(path_map_).MarkVisited(path_voxels_.front());
    path_.erase(path_.begin());
    path_voxels_.erase(path_voxels_.begin());
  }
  if (path_.size() == 1 && (path_.front() - position_m_).norm() < kArrive_m && obs.state.velocity_mps.norm() < 0.6) {
    if (mark_path_visited_ && maps_ && path_map_ < maps_->MapCount())
      maps_->map(path_map_).MarkVisited(path_voxels_.front());
    hold_m_ = path_.front();
    path_.clear();
    // path_voxels_ keeps the last voxel: where the vehicle is, for the layer task.
  }

  if (path_.empty()) {
    sp.position_m = hold_m_;
    sp.yaw_rad = hold_yaw_rad_;
  } else {
    const Vec3 to = path_.front() - position_m_;
    const double d = to.norm();
    // Near the structure: position setpoints, voxel by voxel (no corner cutting at cruise speed).
    bool near_structure = false;
    if (maps_) {
      const VoxelMap& gm = maps_->global();
      for (const Vec3& p : {position_m_, path_.front()}) {
        const VoxelIndex v = gm.IndexOf(p);
        for (const VoxelIndex& dv : map::AllNeighbours()) {
          const VoxelIndex n = v + dv;
          if (gm.Contains(n) && gm.IsOccupied(n) && gm.CenterOf(n).z() > config_.map.ground_clearance_m)
            near_structure = true;
        }
      }
    }
    if (!near_structure && (d > config_.velocity_mode_beyond_m || path_.size() > 1)) {
      sp.velocity_mps = to / std::max(d, 1e-6) * config_.cruise_speed_mps;
    } else {
      sp.position_m = path_.front();
    }
    if (std::hypot(to.x(), to.y()) > 0.5) hold_yaw_rad_ = std::atan2(to.y(), to.x());
    sp.yaw_rad = hold_yaw_rad_;
    hold_m_ = path_.front();
  }
  out.setpoint = sp;
  out.gimbal = g;
}

sim::PlannerOutput CaricVehiclePlanner::Tick(const sim::Observation& obs) {
  sim::PlannerOutput out;
  now_s_ = obs.time_s;
  position_m_ = obs.state.position_m;
  yaw_rad_ = obs.state.yaw_rad;
  if (!started_) {
    started_ = true;
    start_m_ = position_m_;
    last_scan_s_ = now_s_;
    home_m_ = start_m_ + Vec3(0, 0, config_.home_height_m);
    hold_m_ = home_m_;
    hold_yaw_rad_ = yaw_rad_;
    if (obs.roster != nullptr) {
      for (const sim::RosterEntry& e : *obs.roster) {
        roles_[e.name] = e.role;
        roster_.push_back(e.name);
      }
    }
  }
  if (!obs.alive) return out;

  if (!obs.scans.empty()) last_scan_s_ = now_s_;
  for (const sim::Message& m : obs.inbox) HandleMessage(m, obs, out);

  if (!team_) {
    msg::RosterReport report;
    report.role = IsExplorer() ? 1 : 2;
    report.start_m = start_m_;
    out.outbox.push_back(sim::Message{"", sim::kBroadcast, report});
  }

  // A follower is where it is: its voxel of the current box's submap is free.
  if (maps_ && !IsExplorer() && box_ + 1 < maps_->MapCount()) {
    VoxelMap& sm = maps_->map(static_cast<std::uint16_t>(box_ + 1));
    const VoxelIndex here = sm.IndexOf(position_m_);
    if (sm.Contains(here)) sm.MarkSeen(here);
  }

  // Mapping (explorers) and sharing.
  if (maps_ && IsExplorer()) {
    const std::vector<Vec3> others = OtherPositions();
    std::vector<map::MapVoxel> fresh;
    const std::uint16_t box_map = static_cast<std::uint16_t>(box_ + 1);
    const bool carve = config_.fly_seen_free_only && team_ && box_map < maps_->MapCount();
    for (const sim::LidarScan& scan : obs.scans) {
      maps_->InsertScan(scan.points_W_m, position_m_, others, &fresh);
      // The free space the followers may fly through, in the current box's submap only.
      if (carve) maps_->CarveScan(scan.points_W_m, scan.origin_W_m, box_map, &fresh);
    }
    share_.Record(fresh);
    if (team_ && now_s_ - last_share_s_ >= config_.replan_period_s) {
      last_share_s_ = now_s_;
      for (const std::string& member : team_->team.photographers) {
        const auto it = others_.find(member);
        if (it == others_.end() || now_s_ - it->second.heard_s > kHeardRecently_s) continue;
        std::optional<map::MapUpdate> update = share_.MakeUpdate(member);
        if (update) out.outbox.push_back(sim::Message{"", member, std::move(*update)});
      }
    }
    // Unacknowledged commands, every tick to the members heard recently.
    for (const auto& [member, command] : pending_) {
      const auto it = others_.find(member);
      if (it == others_.end() || now_s_ - it->second.heard_s > kHeardRecently_s) continue;
      out.outbox.push_back(sim::Message{"", member, command});
    }
  }
  if (maps_ && !IsExplorer() && team_ && map_acknowledged_ > 0 && now_s_ - last_share_s_ >= config_.replan_period_s) {
    last_share_s_ = now_s_;
    out.outbox.push_back(
        sim::Message{"", team_->team.leader, map::MapUpdateAck{map_acknowledged_}});
  }

  Decide(obs, out);
  MoveAndAim(obs, out);
  KeepSeparation(out);

  if (now_s_ - last_intent_s_ >= config_.intent_period_s - 1e-9) {
    last_intent_s_ = now_s_;
    msg::PositionReport report;
    report.position_m = position_m_;
    report.velocity_mps = obs.state.velocity_mps;
    report.yaw_rad = yaw_rad_;
    out.outbox.push_back(sim::Message{"", sim::kBroadcast, report});
    if (maps_) {
      const VoxelMap& gm = maps_->global();
      msg::MotionIntent intent;
      intent.current_m = gm.CenterOf(gm.IndexOf(position_m_));
      intent.next_m = path_.empty() ? intent.current_m : gm.CenterOf(gm.IndexOf(path_.front()));
      out.outbox.push_back(sim::Message{"", sim::kBroadcast, intent});
    }
  }
  out.status = Status();
  return out;
}

std::string CaricVehiclePlanner::Status() const {
  static constexpr const char* kPhaseNames[] = {"wait assignment", "transfer",     "wait at entry",
                                                "explore region",  "deliver cmd",  "inspect",
                                                "wait team",       "return home",  "home"};
  std::string status = kPhaseNames[static_cast<int>(phase_)];
  if (team_ && phase_ != Phase::kWaitAssignment && phase_ != Phase::kReturnHome && phase_ != Phase::kHome) {
    status += " box " + std::to_string(box_ + 1) + "/" + std::to_string(team_->boxes.size());
  }
  if (!path_.empty()) {
    char to[48];
    std::snprintf(to, sizeof to, " to (%.0f, %.0f, %.0f)", path_.back().x(), path_.back().y(), path_.back().z());
    status += to;
  }
  return status;
}

}  // namespace si::strategy
