// FrontierExplorer's parts besides exploring the frontier: the take-off, the approach to boxes not
// seen yet or to their unknown parts, the separation push, holding, and the capture gimbal.

#include <algorithm>
#include <cmath>

#include "peers/free_space_search.h"
#include "peers/frontier_explorer.h"
#include "peers/surface_aim.h"

namespace si::peers {

Vec3 FrontierExplorer::Separation(const sim::Observation& obs) const {
  Vec3 push = Vec3::Zero();
  for (const auto& [peer, p] : peer_positions_) {
    const auto heard = peer_heard_s_.find(peer);
    if (heard == peer_heard_s_.end() || obs.time_s - heard->second > 1.0) continue;
    const Vec3 away = obs.state.position_m - p;
    const double d = away.norm();
    if (d >= config_.separation_m || d < 1e-6) continue;
    push += away / d * config_.cruise_speed_mps * 1.5 * (config_.separation_m - d) / config_.separation_m;
  }
  return push;
}

sim::PlannerOutput FrontierExplorer::Hold(const Vec3& at_m, double yaw_rad) const {
  sim::PlannerOutput out;
  out.setpoint = sim::Setpoint::HoldAt(at_m, yaw_rad);
  return out;
}

sim::GimbalCommand FrontierExplorer::AimGimbal(const sim::Observation& obs) {
  if (config_.gimbal != GimbalAim::kSurface || !map_) return {};  // zero: along the heading
  if (obs.time_s + 1e-9 >= next_surface_s_) {
    next_surface_s_ = obs.time_s + config_.surface_period_s;
    surface_m_ = NearestSurface(*map_, obs.state.position_m, obs.state.yaw_rad, config_.surface_range_m, config_.reach);
  }
  if (!surface_m_) return {};
  return GimbalToward(obs.state.position_m, obs.state.yaw_rad, *surface_m_, config_.reach);
}

void FrontierExplorer::ApproachBoxes(const sim::Observation& obs) {
  const Vec3 at = obs.state.position_m;
  std::optional<Vec3> best;
  Vec3 best_center = Vec3::Zero();
  for (const auto& box : *obs.boxes) {
    const Vec3 half = box.size_m / 2;
    const Vec3 local = box.ToBox(at).cwiseMax(-half).cwiseMin(half);
    const Vec3 p = box.ToWorld(local);
    if (!best || (p - at).norm() < (*best - at).norm()) {
      best = p;
      best_center = box.center_m;
    }
  }
  // Stand off the box by half the sensor range (at most 5 m), at the takeoff altitude or above.
  const Vec3 out = (at - *best).norm() > 1e-6 ? (at - *best).normalized() : Vec3::UnitX();
  Vec3 goal = *best + out * std::min(5.0, config_.viewpoints.sensor_range_m / 2);
  goal.z() = std::max(goal.z(), config_.takeoff_altitude_m);
  if (const auto band = DeafBand(obs)) goal.z() = std::clamp(goal.z(), band->first, band->second);
  const Vec3 look = best_center - goal;
  Viewpoint vp{goal, std::atan2(look.y(), look.x()), 0};
  target_ = Target{vp, {}, best_center};
  target_since_s_ = obs.time_s;
  next_path_s_ = obs.time_s;
  done_ = false;
}

bool FrontierExplorer::ApproachUnknown(const sim::Observation& obs) {
  // Ours: no frontier in reach while most of the boxes is still unknown (frontiers with no safe
  // viewpoint yet, a team out of sight): on toward the nearest unknown part rather than holding.
  if (2 * map_->KnownInScope() >= map_->InScopeCount()) return false;
  const auto unknown = NearestUnknownInScope(*map_, obs.state.position_m, stuck_m_, config_.approach_stuck_radius_m);
  if (!unknown) return false;
  const Vec3 goal = map_->Center(*unknown);
  const Vec3 look = goal - obs.state.position_m;
  target_ = Target{Viewpoint{goal, std::atan2(look.y(), look.x()), 0}, {}, goal};
  target_since_s_ = obs.time_s;
  next_path_s_ = obs.time_s;
  done_ = false;
  return true;
}

std::optional<std::pair<double, double>> FrontierExplorer::DeafBand(const sim::Observation& obs) const {
  if (config_.deaf_after_s <= 0 || obs.roster == nullptr || obs.boxes == nullptr) return std::nullopt;
  if (!first_tick_s_ || obs.time_s - *first_tick_s_ < config_.deaf_after_s) return std::nullopt;
  for (const auto& [peer, heard_s] : peer_heard_s_) {
    if (obs.time_s - heard_s < config_.deaf_after_s) return std::nullopt;  // someone heard lately
  }
  int index = 0;
  int n = 0;
  for (const auto& entry : *obs.roster) {
    if (entry.role == sim::NodeRole::kGcs) continue;
    if (entry.name == name_) index = n;
    ++n;
  }
  if (n < 2) return std::nullopt;  // alone: nobody to keep off
  const double lo = config_.viewpoints.min_altitude_m;
  double top = lo;
  for (const auto& box : *obs.boxes) {
    const Vec3 h = box.size_m / 2;
    for (int c = 0; c < 8; ++c) {
      top = std::max(top, box.ToWorld(Vec3(c & 1 ? h.x() : -h.x(), c & 2 ? h.y() : -h.y(), c & 4 ? h.z() : -h.z())).z());
    }
  }
  const double slice = std::max(config_.deaf_band_min_m, (top - lo) / n);
  const double gap = config_.deaf_band_gap_m / 2;
  return std::make_pair(lo + slice * index + (index > 0 ? gap : 0.0),
                        index + 1 < n ? lo + slice * (index + 1) - gap : 1e9);
}

std::optional<sim::Setpoint> FrontierExplorer::TakeOff(const sim::Observation& obs) {
  if (!takeoff_) {
    int index = 0;
    if (obs.roster != nullptr) {
      for (const auto& entry : *obs.roster) {
        if (entry.name == name_) break;
        if (entry.role != sim::NodeRole::kGcs) ++index;
      }
    }
    TakeoffParams p;
    p.altitude_m = config_.takeoff_altitude_m + config_.takeoff_stagger_m * index;
    p.min_altitude_m = config_.viewpoints.min_altitude_m;
    p.speed_mps = config_.cruise_speed_mps;
    p.peer_gap_m = config_.takeoff_peer_gap_m;
    p.replan_period_s = config_.replan_period_s;
    p.max_expansions = config_.astar_max_expansions;
    takeoff_.emplace(p);
    staggered_altitude_m_ = p.altitude_m;
  }
  // Hearing nobody: up to the own altitude band before anything else.
  const auto band = DeafBand(obs);
  takeoff_->set_altitude(band ? std::max(staggered_altitude_m_, std::min(band->first + 0.5, band->second))
                              : staggered_altitude_m_);
  std::vector<Vec3> peers;
  for (const auto& [peer, p] : peer_positions_) {
    if (obs.time_s - peer_heard_s_[peer] <= 1.0) peers.push_back(p);
  }
  return takeoff_->Step(*map_, obs, peers);
}

}  // namespace si::peers
