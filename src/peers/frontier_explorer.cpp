#include "peers/frontier_explorer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "map/voxel_traversal.h"
#include "peers/free_space_search.h"
#include "peers/surface_aim.h"
#include "routing/tour.h"

namespace si::peers {

FrontierPlannerConfig FuelConfig() {
  FrontierPlannerConfig c;
  c.viewpoints.sensor_range_m = 4.5;
  c.viewpoints.hfov_deg = 80.0;
  c.viewpoints.vfov_deg = 64.0;
  c.viewpoints.min_distance_m = 2.0;
  c.viewpoints.max_distance_m = 3.5;
  // Ours: unknown space is not flown through, even outside the boxes (FUEL's 4.5 m camera flew blind
  // into parts of random structures outside every box, descending below its level view).
  c.viewpoints.unknown_outside_scope_safe = false;
  return c;
}

FrontierPlannerConfig FuelPlusConfig() {
  FrontierPlannerConfig c = FuelConfig();
  c.viewpoints.sensor_range_m = 50.0;
  c.viewpoints.min_distance_m = 3.0;
  c.viewpoints.max_distance_m = 6.0;
  c.depth_pixel_stride = 1;
  c.clusters.min_cluster_voxels = 4;
  return c;
}

FrontierExplorer::FrontierExplorer(const FrontierPlannerConfig& config, std::string name)
    : config_(config), name_(std::move(name)) {
  astar_.max_expansions = config.astar_max_expansions;
}

namespace {
std::array<std::int16_t, 3> Pack(const VoxelIndex& v) {
  return {static_cast<std::int16_t>(v.x), static_cast<std::int16_t>(v.y), static_cast<std::int16_t>(v.z)};
}
VoxelIndex Unpack(const std::array<std::int16_t, 3>& a) { return {a[0], a[1], a[2]}; }
}  // namespace

void FrontierExplorer::Sense(const sim::Observation& obs, std::vector<sim::Message>& outbox) {
  if (!map_) {
    if (obs.boxes == nullptr || obs.boxes->empty()) return;
    // The grid reaches this vehicle's own spawn too: it maps where it takes off (a spawn may lie far
    // from the boxes, among structure outside them).
    std::optional<Vec3> spawn = obs.state.position_m;
    const auto too_big = [](const VoxelIndex& d) {
      return std::max({d.x, d.y, d.z}) > FrontierMap::kMaxVoxelsPerAxis ||
             static_cast<std::int64_t>(d.x) * d.y * d.z > FrontierMap::kMaxVoxels;
    };
    // A spawn too far to map together with the boxes: the boxes' grid alone.
    if (too_big(FrontierMap::GridDims(*obs.boxes, config_.map, spawn))) spawn.reset();
    const VoxelIndex d = FrontierMap::GridDims(*obs.boxes, config_.map, spawn);
    if (too_big(d)) {
      // The simulator stops a planner that throws and records why.
      throw std::runtime_error("frontier map: the boxes need " + std::to_string(d.x) + " x " + std::to_string(d.y) +
                               " x " + std::to_string(d.z) + " voxels, more than this planner supports");
    }
    map_ = std::make_unique<FrontierMap>(*obs.boxes, config_.map, spawn);
  }
  if (!first_tick_s_) first_tick_s_ = obs.time_s;
  for (const auto& message : obs.inbox) {
    peer_heard_s_[message.from] = obs.time_s;
    if (const auto* report = message.payload.As<msg::PositionReport>()) {
      peer_positions_[message.from] = report->position_m;
    } else if (const auto* delta = message.payload.As<msg::FrontierMapDelta>()) {
      for (const auto& v : delta->occupied_voxels) map_->MarkOccupied(map_->FromShared(Unpack(v)));
      for (const auto& v : delta->free_voxels) map_->MarkFree(map_->FromShared(Unpack(v)));
    }
  }
  const std::size_t before = map_->log().size();
  for (const auto& image : obs.depth_images) map_->IntegrateDepth(image, config_.depth_pixel_stride);
  own_changes_.insert(own_changes_.end(), map_->log().begin() + static_cast<std::ptrdiff_t>(before), map_->log().end());

  if (obs.time_s + 1e-9 >= next_position_s_) {
    next_position_s_ = obs.time_s + config_.position_period_s;
    sim::Message position;
    position.to = sim::kBroadcast;
    position.payload = msg::PositionReport{obs.state.position_m, obs.state.velocity_mps, obs.state.yaw_rad};
    outbox.push_back(std::move(position));
  }
  if (obs.time_s + 1e-9 < next_share_s_) return;
  next_share_s_ = obs.time_s + config_.share_period_s;
  for (const auto& [peer, heard_s] : peer_heard_s_) {
    if (obs.time_s - heard_s > 2.5 * config_.share_period_s) continue;  // out of reach: keep for later
    std::size_t& sent = sent_[peer];
    if (sent >= own_changes_.size()) continue;
    msg::FrontierMapDelta delta;
    const std::size_t end = std::min(own_changes_.size(), sent + config_.max_voxels_per_message);
    for (std::size_t i = sent; i < end; ++i) {
      const auto packed = Pack(map_->ToShared(map_->FromLinear(own_changes_[i].voxel)));
      (own_changes_[i].state == VoxelState::kOccupied ? delta.occupied_voxels : delta.free_voxels).push_back(packed);
    }
    sent = end;
    sim::Message m;
    m.to = peer;
    m.payload = std::move(delta);
    outbox.push_back(std::move(m));
  }
}

bool FrontierExplorer::PathAheadBlocked(const Vec3& at_m) const {
  std::vector<Vec3> ahead{at_m};
  const bool direct = path_.empty() || (target_->viewpoint.position_m - at_m).norm() <= config_.approach_radius_m;
  if (direct) {
    ahead.push_back(target_->viewpoint.position_m);
  } else {
    for (std::size_t i = path_index_;
         i < path_.size() && ahead.size() <= static_cast<std::size_t>(config_.path_check_points); ++i) {
      ahead.push_back(path_[i]);
    }
  }
  const VoxelIndex start = map_->IndexOf(at_m);
  const int r = std::max(1, map_->clearance_voxels());
  bool blocked = false;
  for (std::size_t i = 0; i + 1 < ahead.size() && !blocked; ++i) {
    map::TraverseSegment(map_->ToVoxelUnits(ahead[i]), map_->ToVoxelUnits(ahead[i + 1]), [&](const VoxelIndex& v) {
      if (!map_->InBounds(v)) return true;
      const VoxelIndex d = v - start;
      const bool next_to_start = std::abs(d.x) <= r && std::abs(d.y) <= r && std::abs(d.z) <= r;
      // Near the start only an obstacle itself counts (the way out of the clearance zone, as in A*).
      blocked = map_->At(v) == VoxelState::kOccupied || (!next_to_start && map_->NearOccupied(v));
      // Ours: the straight way to the viewpoint (not an A* path's) does not cut through space never seen
      // (beyond the voxels around the vehicle).
      const bool beside = std::abs(d.x) <= 1 && std::abs(d.y) <= 1 && std::abs(d.z) <= 1;
      blocked =
          blocked || (direct && !beside && !SafeVoxel(*map_, v, -1e9, config_.viewpoints.unknown_outside_scope_safe) &&
                      map_->At(v) == VoxelState::kUnknown);
      return !blocked;
    });
  }
  return blocked;
}

void FrontierExplorer::DropTarget(bool make_dormant) {
  if (target_ && make_dormant && map_) {
    for (const auto& v : target_->cluster) {
      if (map_->IsFrontier(v)) map_->SetDormant(v);
    }
    if (target_->cluster.empty()) stuck_m_.push_back(target_->viewpoint.position_m);  // an approach given up
  }
  target_.reset();
  path_.clear();
  path_index_ = 0;
  dwell_since_s_ = -1.0;
}

void FrontierExplorer::Replan(const sim::Observation& obs, const std::function<bool(const FrontierCluster&)>& prefer) {
  next_replan_s_ = obs.time_s + config_.replan_period_s;
  std::vector<FrontierCluster> clusters = ClusterFrontier(map_->FrontierVoxels(), config_.clusters);
  std::map<std::vector<VoxelIndex>, std::optional<Viewpoint>> cache;
  struct Candidate {
    Viewpoint viewpoint;
    std::size_t cluster;
    bool preferred;
  };
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < clusters.size(); ++i) {
    std::optional<Viewpoint> vp;
    if (const auto it = viewpoint_cache_.find(clusters[i].voxels); it != viewpoint_cache_.end()) {
      vp = it->second;
    } else {
      vp = ChooseViewpoint(*map_, clusters[i], config_.viewpoints);
    }
    cache.emplace(clusters[i].voxels, vp);
    if (!vp) {
      // Nowhere safe to look at it from: FUEL drops such frontiers.
      for (const auto& v : clusters[i].voxels) map_->SetDormant(v);
      continue;
    }
    candidates.push_back({*vp, i, !prefer || prefer(clusters[i])});
  }
  viewpoint_cache_ = std::move(cache);
  if (const auto band = DeafBand(obs)) {  // hearing nobody: only targets in the own altitude band
    std::erase_if(candidates, [&](const Candidate& c) {
      return c.viewpoint.position_m.z() < band->first || c.viewpoint.position_m.z() > band->second;
    });
  }
  const bool any_preferred =
      std::any_of(candidates.begin(), candidates.end(), [](const Candidate& c) { return c.preferred; });
  if (any_preferred) {
    std::erase_if(candidates, [](const Candidate& c) { return !c.preferred; });
  }
  if (candidates.empty()) {
    DropTarget(false);
    if (map_->KnownInScope() == 0) {
      ApproachBoxes(obs);
      return;
    }
    if (ApproachUnknown(obs)) return;
    done_ = true;
    return;
  }
  done_ = false;
  const Vec3 at = obs.state.position_m;
  std::stable_sort(candidates.begin(), candidates.end(), [&](const Candidate& a, const Candidate& b) {
    return (a.viewpoint.position_m - at).squaredNorm() < (b.viewpoint.position_m - at).squaredNorm();
  });
  if (candidates.size() > static_cast<std::size_t>(config_.tour_max_viewpoints)) {
    candidates.resize(static_cast<std::size_t>(config_.tour_max_viewpoints));
  }
  std::vector<Vec3> points;
  for (const auto& c : candidates) points.push_back(c.viewpoint.position_m);
  const std::vector<int> tour = routing::TwoOpt(at, points, routing::GreedyTour(at, points));
  const Candidate& first = candidates[static_cast<std::size_t>(tour.front())];
  if (target_ && (target_->viewpoint.position_m - first.viewpoint.position_m).norm() < 1.0) return;  // same target
  DropTarget(false);
  const FrontierCluster& cluster = clusters[first.cluster];
  target_ = Target{first.viewpoint, cluster.voxels, map_->origin_m() + map_->voxel_size_m() * cluster.centroid_vox};
  target_since_s_ = obs.time_s;
  next_path_s_ = obs.time_s;  // plan now
}

bool FrontierExplorer::PlanPath(const sim::Observation& obs) {
  next_path_s_ = obs.time_s + config_.replan_period_s;
  const VoxelIndex start = map_->IndexOf(obs.state.position_m);
  const VoxelIndex goal = map_->IndexOf(target_->viewpoint.position_m);
  path_index_ = 0;
  if (!map_->InBounds(start)) {  // outside the mapped grid (no structure there): fly straight
    path_ = {target_->viewpoint.position_m};
    return true;
  }
  const double min_alt = config_.viewpoints.min_altitude_m;
  const bool unknown_ok = config_.viewpoints.unknown_outside_scope_safe;
  // Hearing nobody: within the own altitude band, or in the own column (to get there).
  const auto band = DeafBand(obs);
  const auto safe = [&](const VoxelIndex& v) {
    if (!SafeVoxel(*map_, v, min_alt, unknown_ok)) return false;
    if (!band || (v.x == start.x && v.y == start.y)) return true;
    const double z = map_->Center(v).z();
    return z >= band->first && z <= band->second;
  };
  // Inside the clearance zone (an overshoot, a push from a peer, a surface mapped late): out of it first,
  // by the fewest steps through voxels not occupied. Planning through the zone itself would let a drone
  // crawl along a surface, the zone moving with it at every replan.
  std::vector<VoxelIndex> escape{start};
  if (!safe(start)) {
    auto way_out = BreadthFirstPath(
        *map_, start, [&](const VoxelIndex& v) { return map_->At(v) != VoxelState::kOccupied; }, safe,
        config_.escape_max_expansions);
    if (!way_out) return false;
    escape = std::move(*way_out);
  }
  const VoxelIndex from = escape.back();
  search::GridView grid{search::IndexBox{{0, 0, 0}, {map_->dims().x - 1, map_->dims().y - 1, map_->dims().z - 1}},
                        [&](const VoxelIndex& v) { return !safe(v); }};
  std::vector<VoxelIndex> others;
  for (const auto& [peer, p] : peer_positions_) {
    if (obs.time_s - peer_heard_s_[peer] < 2.5 * config_.share_period_s) others.push_back(map_->IndexOf(p));
  }
  // Nothing of the boxes seen yet and the stand-off point not known to be safe: as near it as the known
  // free space reaches (the camera, looking along the way, carves more at every step).
  VoxelIndex to = goal;
  const bool partial = target_->cluster.empty() && !safe(goal);
  if (partial) {
    // Not where it got stuck before (in front of a wall between it and the boxes, say): the known free
    // space nearest the boxes elsewhere, so that the camera carves a way round.
    const auto fresh = [&](const VoxelIndex& v) {
      return std::none_of(stuck_m_.begin(), stuck_m_.end(), [&](const Vec3& p) {
        return (map_->Center(v) - p).norm() < config_.approach_stuck_radius_m;
      });
    };
    to = NearestReachable(*map_, from, safe, target_->viewpoint.position_m, config_.astar_max_expansions, fresh);
    // Nowhere nearer than a voxel or so: a dead end, tried elsewhere next time.
    if ((map_->Center(to) - obs.state.position_m).norm() < 1.5 * map_->voxel_size_m()) {
      stuck_m_.push_back(obs.state.position_m);
    }
  }
  const search::AStarResult r = search::FindPath(grid, from, to, others, astar_);
  if (r.status != search::SearchStatus::kFound) return false;
  path_.clear();
  for (std::size_t i = 1; i < escape.size(); ++i) path_.push_back(map_->Center(escape[i]));
  for (std::size_t i = 1; i < r.path.size(); ++i) path_.push_back(map_->Center(r.path[i]));
  if (!partial) {
    path_.push_back(target_->viewpoint.position_m);
  } else if (path_.empty()) {
    path_.push_back(map_->Center(from));  // nowhere nearer yet: hold here, facing the boxes
  }
  return true;
}

sim::PlannerOutput FrontierExplorer::Act(const sim::Observation& obs,
                                         const std::function<bool(const FrontierCluster&)>& prefer) {
  sim::PlannerOutput out = Fly(obs, prefer);
  out.gimbal = AimGimbal(obs);
  return out;
}

sim::PlannerOutput FrontierExplorer::Fly(const sim::Observation& obs,
                                         const std::function<bool(const FrontierCluster&)>& prefer) {
  const Vec3 at = obs.state.position_m;
  if (!map_) return Hold(at, obs.state.yaw_rad);
  if (!airborne_) {
    if (const auto s = TakeOff(obs)) {
      sim::PlannerOutput out;
      out.setpoint = *s;
      return out;
    }
    airborne_ = true;
  }
  if (config_.end_hold_s > 0 && obs.time_limit_s > 0 && obs.mission_time_s > 0 &&
      obs.time_limit_s - obs.mission_time_s < config_.end_hold_s) {
    DropTarget(false);
    if (!hold_m_) {
      hold_m_ = at;
      hold_yaw_rad_ = obs.state.yaw_rad;
    }
    return Hold(*hold_m_, hold_yaw_rad_);
  }
  if (target_ && dwell_since_s_ >= 0 && obs.time_s - dwell_since_s_ >= config_.dwell_s) {
    DropTarget(true);  // looked at it: what is still unknown there cannot be seen from here
    next_replan_s_ = obs.time_s;
  }
  if (target_ && dwell_since_s_ < 0 && obs.time_s - target_since_s_ > config_.target_timeout_s) {
    DropTarget(true);  // not reached in time: give it up
    next_replan_s_ = obs.time_s;
  }
  if (dwell_since_s_ < 0 && obs.time_s + 1e-9 >= next_replan_s_) Replan(obs, prefer);
  for (int attempt = 0; target_ && path_.empty() && attempt < 3; ++attempt) {
    if (PlanPath(obs)) break;
    DropTarget(true);  // unreachable in the known free space
    Replan(obs, prefer);
  }
  if (!target_) {
    if (!hold_m_) {
      hold_m_ = at;
      hold_yaw_rad_ = obs.state.yaw_rad;
    }
    return Hold(*hold_m_, hold_yaw_rad_);
  }
  hold_m_.reset();
  const bool blocked = dwell_since_s_ < 0 && PathAheadBlocked(at);
  if (dwell_since_s_ < 0 && (blocked || obs.time_s + 1e-9 >= next_path_s_)) {
    if (!PlanPath(obs)) {
      DropTarget(true);
      next_replan_s_ = obs.time_s;
      return Hold(at, obs.state.yaw_rad);
    }
  }
  const Viewpoint& vp = target_->viewpoint;
  const double to_goal = (vp.position_m - at).norm();
  sim::PlannerOutput out;
  sim::Setpoint s;
  const bool vp_safe = SafeVoxel(*map_, map_->IndexOf(vp.position_m), config_.viewpoints.min_altitude_m,
                                 config_.viewpoints.unknown_outside_scope_safe) ||
                       !map_->InBounds(map_->IndexOf(at));
  if ((to_goal <= config_.approach_radius_m && vp_safe && !blocked) || path_.empty()) {
    s.position_m = vp.position_m;
    s.yaw_rad = vp.yaw_rad;
    if (to_goal <= config_.arrival_radius_m && dwell_since_s_ < 0) dwell_since_s_ = obs.time_s;
  } else {
    while (path_index_ + 1 < path_.size() && (path_[path_index_] - at).norm() < 1.5) ++path_index_;
    const Vec3 carrot = path_[path_index_];
    const Vec3 d = carrot - at;
    const double n = d.norm();
    if (n < 1e-6) {
      s.position_m = carrot;
      const Vec3 look = vp.position_m - at;
      s.yaw_rad = look.head<2>().norm() > 0.3 ? std::atan2(look.y(), look.x()) : obs.state.yaw_rad;
    } else {
      s.velocity_mps = d / n * config_.cruise_speed_mps;  // position term off: velocity mode
      if (d.head<2>().norm() > 0.3)
        s.yaw_rad = std::atan2(d.y(), d.x());
      else
        s.yaw_rad = obs.state.yaw_rad;
    }
  }
  const Vec3 push = Separation(obs);
  if (push.squaredNorm() > 0) {  // a peer too near: velocity mode, away from it
    const Vec3 along = s.position_m.norm() > 0.01 ? Vec3(s.position_m - at) : Vec3(s.velocity_mps);
    const Vec3 v =
        (along.norm() > 1e-6 ? Vec3(along.normalized() * 0.5 * config_.cruise_speed_mps) : Vec3::Zero()) + push;
    s.position_m = Vec3::Zero();
    s.velocity_mps = v.norm() > 1e-3 ? v : push;
  }
  out.setpoint = s;
  return out;
}

std::string FrontierExplorer::Status() const {
  if (takeoff_ && !takeoff_->done()) return takeoff_->Status();
  if (!target_) return "hold";
  const Vec3& p = target_->viewpoint.position_m;
  char text[48];
  std::snprintf(text, sizeof text, "%s (%.0f, %.0f, %.0f)", dwell_since_s_ >= 0 ? "dwell at" : "to viewpoint", p.x(),
                p.y(), p.z());
  return text;
}

sim::PlannerOutput FrontierPlanner::Tick(const sim::Observation& obs) {
  std::vector<sim::Message> outbox;
  explorer_.Sense(obs, outbox);
  sim::PlannerOutput out = explorer_.Act(obs, {});
  out.outbox = std::move(outbox);
  out.status = explorer_.Status();
  return out;
}

}  // namespace si::peers
