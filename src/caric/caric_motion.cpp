#include "caric/caric_motion.h"

#include <algorithm>
#include <cmath>

#include "search/astar.h"
#include "search/priority.h"

namespace si::caric {
namespace {

using map::VoxelIndex;
using map::VoxelMap;

constexpr double kPassWaypoint_m = 1.2;  // an intermediate waypoint is passed within this

double WrapAngle(double a) { return std::remainder(a, 2.0 * kPi); }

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

void SetPath(CaricVehicle& v, const VoxelMap& m, const std::vector<VoxelIndex>& voxels) {
  CaricMotionState& motion = v.motion;
  motion.path.clear();
  motion.path_voxels.clear();
  // The first voxel is where the vehicle is.
  for (std::size_t i = 1; i < voxels.size(); ++i) {
    motion.path.push_back(m.CenterOf(voxels[i]));
    motion.path_voxels.push_back(voxels[i]);
  }
}

bool PlanTo(CaricVehicle& v, const Vec3& target_W, std::uint16_t map_id, int max_expansions,
            const std::vector<std::string>& ignore) {
  CaricMotionState& motion = v.motion;
  motion.last_plan_s = v.now_s;
  motion.path.clear();
  motion.path_voxels.clear();
  motion.mark_path_visited = false;
  // `seen_guard`: a submap whose unseen voxels also block a global-map search inside it.
  const auto try_map = [&](std::uint16_t id, bool inflate, const VoxelMap* seen_guard) -> bool {
    search::AStarConfig astar = v.config.astar;
    // A goal that is only reachable close to the structure would make the clearance search expand its
    // whole budget each replan; it gets a share of it, then the plain search runs.
    astar.max_expansions =
        inflate ? std::max(1, static_cast<int>(v.config.clearance_search_share * max_expansions)) : max_expansions;
    const VoxelMap& m = v.maps->map(id);
    VoxelIndex start = m.IndexOf(v.position_m);
    const VoxelIndex goal = m.IndexOf(target_W);
    if (!m.Contains(start) || !m.Contains(goal)) return false;
    search::GridView view = v.View(m);
    if (inflate) {
      // Travel between boxes keeps a voxel of clearance from the structure (not at the ends).
      const VoxelIndex from = start;
      view.blocked = [&m, goal, from](const VoxelIndex& voxel) {
        if (m.IsOccupied(voxel)) return true;
        if (voxel == goal || voxel == from) return false;
        for (const VoxelIndex& d : map::FaceNeighbours()) {
          const VoxelIndex n = voxel + d;
          if (m.Contains(n) && m.IsOccupied(n) && m.CenterOf(n).z() > 0.0) return true;
        }
        return false;
      };
    }
    const std::vector<VoxelIndex> obstacles = v.Obstacles(m, ignore);
    if (!v.Passable(m, start)) {
      // Mapped into an occupied voxel (noise near a surface): start from the nearest free neighbour.
      double best = 1e18;
      bool found = false;
      for (const VoxelIndex& d : map::AllNeighbours()) {
        const VoxelIndex n = start + d;
        if (!v.Passable(m, n)) continue;
        const double dist = (m.CenterOf(n) - v.position_m).norm();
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
      view.blocked = [&m, seen_guard, goal, from = start, inner = std::move(view.blocked)](const VoxelIndex& voxel) {
        if (inner(voxel)) return true;
        if (voxel == goal || voxel == from) return false;
        const VoxelIndex s = seen_guard->IndexOf(m.CenterOf(voxel));
        return seen_guard->Contains(s) && !seen_guard->IsSeen(s);
      };
    }
    const search::AStarResult r = search::FindPath(view, start, goal, obstacles, astar);
    if (r.status != search::SearchStatus::kFound) return false;
    std::vector<VoxelIndex> voxels = r.path;
    if (voxels.front() != m.IndexOf(v.position_m)) voxels.insert(voxels.begin(), m.IndexOf(v.position_m));
    SetPath(v, m, voxels);
    if (motion.path.empty()) {
      motion.path.push_back(m.CenterOf(goal));
      motion.path_voxels.push_back(goal);
    }
    motion.path_map = id;
    return true;
  };
  const VoxelMap* seen_guard = nullptr;
  if (map_id != map::kGlobalMapId && map_id < v.maps->MapCount()) {
    if (try_map(map_id, false, nullptr)) return true;
    // Limited to seen voxels in this submap: so is the way round on the global map, inside it.
    if (v.RequiresSeen(v.maps->map(map_id))) seen_guard = &v.maps->map(map_id);
  }
  // Blind, only the way home may cross the global map.
  if (v.Blind() && v.phase != CaricPhase::kReturnHome) return false;
  // Travel between boxes keeps a voxel of clearance when it can.
  return try_map(map::kGlobalMapId, true, seen_guard) || try_map(map::kGlobalMapId, false, seen_guard);
}

void StartAiming(CaricVehicle& v, const VoxelMap& m, const VoxelIndex& voxel, double time_s) {
  CaricMotionState& motion = v.motion;
  motion.aim_targets.clear();
  motion.aim_index = 0;
  motion.aim_start_s = time_s;
  motion.aim_position_m = v.position_m;
  for (const VoxelIndex& d : map::FaceNeighbours()) {
    const VoxelIndex n = voxel + d;
    if (!m.Contains(n) || !m.IsOccupied(n)) continue;
    const Vec3 c = m.CenterOf(n);
    if (c.z() < v.config.map.ground_clearance_m) continue;  // the ground
    motion.aim_targets.push_back(c);
  }
}

void MoveAndAim(CaricVehicle& v, const sim::Observation& obs, sim::PlannerOutput& out) {
  CaricMotionState& motion = v.motion;
  sim::Setpoint sp;
  sim::GimbalCommand g;
  g.mode = sim::GimbalCommand::Mode::kAngle;
  const double yaw = obs.state.yaw_rad;

  if (!motion.aim_targets.empty()) {
    const GimbalAim aim = AimAt(v.position_m, motion.aim_targets[motion.aim_index], yaw, v.config);
    if (AimReached(aim, yaw, obs.gimbal, v.config)) ++motion.aim_index;
    if (motion.aim_index >= motion.aim_targets.size() ||
        obs.time_s - motion.aim_start_s > v.config.gimbal_visit_timeout_s) {
      motion.aim_targets.clear();
      motion.hold_m = motion.aim_position_m;
      motion.hold_yaw_rad = yaw;
    } else {
      sp = sim::Setpoint::HoldAt(motion.aim_position_m, aim.world_yaw_rad);
      g.yaw = aim.gimbal_yaw_rad;
      g.pitch = aim.pitch_rad;
      out.setpoint = sp;
      out.gimbal = g;
      return;
    }
  }

  // Yield: the next waypoint is another vehicle's voxel.
  motion.blocked = false;
  if (!motion.path.empty() && v.maps) {
    const VoxelMap& gm = v.maps->global();
    const VoxelIndex next = gm.IndexOf(motion.path.front());
    for (const auto& [other, o] : v.others) {
      if (v.now_s - o.heard_s > kCaricIntentValid_s) continue;
      if (v.team && v.phase == CaricPhase::kTransfer && !v.IsExplorer() && other == v.team->team.leader &&
          (o.position_m - motion.path.front()).norm() > 2.0)
        continue;
      const bool in_way = gm.IndexOf(o.position_m) == next ||
                          (o.has_intent && (gm.IndexOf(o.current_m) == next || gm.IndexOf(o.next_m) == next));
      if (!in_way) continue;
      const auto rank_of = [&](const std::string& n) {
        const auto r = v.roles.find(n);
        const bool explorer = r == v.roles.end() || r->second != sim::NodeRole::kPhotographer;
        return search::VehicleRank{explorer ? search::VehicleRole::kExplorer : search::VehicleRole::kPhotographer, n};
      };
      const bool they_rank =
          v.config.yield_rule == YieldRule::kBlockAll || search::HasPriority(rank_of(other), rank_of(v.name));
      if (they_rank || (o.position_m - v.position_m).norm() < v.config.map.voxel_size_m) motion.blocked = true;
    }
    // Too close and heading toward a vehicle that ranks higher (role, then name; whatever the yield
    // rule, so that exactly one of two gives way): stop.
    for (const auto& [other, o] : v.others) {
      if (v.now_s - o.heard_s > kCaricIntentValid_s) continue;
      const Vec3 to_other = o.position_m - v.position_m;
      if (to_other.norm() >= v.config.map.voxel_size_m) continue;
      if ((motion.path.front() - v.position_m).dot(to_other) <= 0.0) continue;
      const auto role_of = [&](const std::string& n) {
        const auto r = v.roles.find(n);
        return r != v.roles.end() && r->second == sim::NodeRole::kPhotographer ? search::VehicleRole::kPhotographer
                                                                               : search::VehicleRole::kExplorer;
      };
      if (search::HasPriority(search::VehicleRank{role_of(other), other}, search::VehicleRank{role_of(v.name), v.name}))
        motion.blocked = true;
    }
  }
  // The map changed under the path (newly seen structure), or the path leaves what may be flown now
  // (the lidar fell silent): stop and replan.
  if (!motion.path.empty() && v.maps && motion.path_map < v.maps->MapCount()) {
    const VoxelMap& pm = v.maps->map(motion.path_map);
    if (motion.path_map == map::kGlobalMapId && v.Blind() && v.phase != CaricPhase::kReturnHome) motion.blocked = true;
    for (const VoxelIndex& voxel : motion.path_voxels) {
      if (pm.Contains(voxel) && !v.Passable(pm, voxel)) {
        motion.blocked = true;
        break;
      }
    }
  }
  if (motion.blocked) {
    // Wait here (where the wait began) and replan around them soon.
    if (!motion.path.empty()) motion.hold_m = v.position_m;
    motion.path.clear();
    motion.path_voxels.clear();
    motion.last_plan_s = v.now_s - v.config.replan_period_s;
  }

  while (motion.path.size() > 1 && (motion.path.front() - v.position_m).norm() < kPassWaypoint_m) {
    if (motion.mark_path_visited && v.maps && motion.path_map < v.maps->MapCount())
      v.maps->map(motion.path_map).MarkVisited(motion.path_voxels.front());
    motion.path.erase(motion.path.begin());
    motion.path_voxels.erase(motion.path_voxels.begin());
  }
  if (motion.path.size() == 1 && (motion.path.front() - v.position_m).norm() < kCaricArrive_m &&
      obs.state.velocity_mps.norm() < 0.6) {
    if (motion.mark_path_visited && v.maps && motion.path_map < v.maps->MapCount())
      v.maps->map(motion.path_map).MarkVisited(motion.path_voxels.front());
    motion.hold_m = motion.path.front();
    motion.path.clear();
    // path_voxels keeps the last voxel: where the vehicle is, for the layer task.
  }

  if (motion.path.empty()) {
    sp = sim::Setpoint::HoldAt(motion.hold_m, motion.hold_yaw_rad);
  } else {
    const Vec3 to = motion.path.front() - v.position_m;
    const double d = to.norm();
    // Near the structure: position setpoints, voxel by voxel (no corner cutting at cruise speed).
    bool near_structure = false;
    if (v.maps) {
      const VoxelMap& gm = v.maps->global();
      for (const Vec3& p : {v.position_m, motion.path.front()}) {
        const VoxelIndex voxel = gm.IndexOf(p);
        for (const VoxelIndex& dv : map::AllNeighbours()) {
          const VoxelIndex n = voxel + dv;
          if (gm.Contains(n) && gm.IsOccupied(n) && gm.CenterOf(n).z() > v.config.map.ground_clearance_m)
            near_structure = true;
        }
      }
    }
    if (!near_structure && (d > v.config.velocity_mode_beyond_m || motion.path.size() > 1)) {
      sp.velocity_mps = to / std::max(d, 1e-6) * v.config.cruise_speed_mps;
    } else {
      sp.position_m = motion.path.front();
    }
    if (std::hypot(to.x(), to.y()) > 0.5) motion.hold_yaw_rad = std::atan2(to.y(), to.x());
    sp.yaw_rad = motion.hold_yaw_rad;
    motion.hold_m = motion.path.front();
  }
  out.setpoint = sp;
  out.gimbal = g;
}

}  // namespace si::caric
