// The motion of a cyclops vehicle: the lattice step of cyclops.md and, ours, the way off the spawn
// on the escape map (escape_map.h) with a bounded, staggered take-off.

#include <algorithm>
#include <cmath>

#include "cyclops/cyclops_planner.h"

namespace si::cyclops {

bool CyclopsVehiclePlanner::TakeoffWait(const sim::Observation& obs, double first_layer_z_m) {
  // One after the other beside a neighbour: the i-th vehicle of the roster waits i x takeoff_stagger_s
  // once it wants to go, and while a drone within takeoff_clearance_m is climbing; never longer than
  // takeoff_wait_max_s (a neighbour that cannot go on hovers at the lowest layer for good).
  if (!takeoff_since_s_) takeoff_since_s_ = obs.time_s;
  if (obs.time_s >= *takeoff_since_s_ + config_.takeoff_wait_max_s) return false;
  bool wait = obs.time_s < *takeoff_since_s_ + config_.takeoff_stagger_s * vehicle_index_;
  for (const auto& [name, p] : in_sight_) {
    const bool climbing = p.z() > 0.2 && p.z() < first_layer_z_m + config_.arrival_radius_m;
    wait = wait || (climbing && (p - obs.state.position_m).head<2>().norm() < config_.takeoff_clearance_m);
  }
  return wait;
}

bool CyclopsVehiclePlanner::Passable(int voxel) const {
  const Vec3 c = escape_.Centre(voxel);
  if (escape_.State(voxel) != EscapeMap::kFree) {
    // Unknown here: free only when its lattice cell is known free (below the floor: the lowest layer's).
    const int cell = lattice_->NearestCell(c);
    if (blocked_[cell] != 0 || (config_.unseen_blocks && seen_[cell] == 0)) return false;
  }
  for (const auto& [name, p] : in_sight_) {
    if ((p - c).head<2>().norm() < config_.separation_m && std::abs(p.z() - c.z()) < config_.escape_voxel_m) {
      return false;
    }
  }
  return true;
}

bool CyclopsVehiclePlanner::ColumnBlocked(const Vec3& p, double top_z_m) const {
  // The lattice cell the climb ends in is blocked (not merely unseen: open sky returns no lidar point,
  // so a free column is never seen free).
  const std::optional<int> cell = lattice_->CellOf(Vec3(p.x(), p.y(), top_z_m));
  if (cell && blocked_[*cell] != 0) return true;
  // A point of the escape map within a voxel of the column.
  const double step_m = config_.escape_voxel_m;
  for (double z_m = p.z(); z_m <= top_z_m + config_.arrival_radius_m; z_m += step_m) {
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        const std::optional<int> v = escape_.VoxelOf(Vec3(p.x() + dx * step_m, p.y() + dy * step_m, z_m));
        if (v && escape_.State(*v) == EscapeMap::kOccupied) return true;
      }
    }
  }
  // A drone in sight above it, near (a neighbour hovering there for good once the wait is over).
  for (const auto& [name, q] : in_sight_) {
    const bool above = q.z() > p.z() + 0.5 && q.z() < top_z_m + 2.0 * config_.arrival_radius_m;
    if (above && (q - p).head<2>().norm() < config_.takeoff_clearance_m) return true;
  }
  return false;
}

std::optional<sim::Setpoint> CyclopsVehiclePlanner::Escape(const sim::Observation& obs, double speed_mps) {
  const Vec3& p = obs.state.position_m;
  const double first_layer_z_m = lattice_->origin_m.z() + 0.5 * lattice_->grid_m;
  const double exit_z_m = first_layer_z_m - config_.arrival_radius_m;
  // Out: in an open cell, at least a voxel inside it horizontally (on a cell's edge or corner the
  // lattice's next cell may be one no lidar ray crossed: hangar, for good).
  const double inner_m = 0.5 * lattice_->grid_m - config_.escape_voxel_m;
  const auto out = [&](const Vec3& q) {
    const std::optional<int> cell = lattice_->CellOf(q);
    if (!cell || overlay_[*cell] != 0 || q.z() < exit_z_m) return false;
    const Vec3 d = q - lattice_->Centre(*cell);
    return std::abs(d.x()) <= inner_m && std::abs(d.y()) <= inner_m;
  };
  const bool low = p.z() < exit_z_m;
  sim::Setpoint hold;
  hold.yaw_rad = obs.state.yaw_rad;
  hold.position_m = p;
  if (!low) {
    // Up: the lattice steps on, unless this drone is on its way out and not out yet.
    if (!escaping_ || out(p)) {
      escaping_ = false;
      return std::nullopt;
    }
  } else if (!escaping_) {
    // The take-off: straight up as before the escape, unless the column is known blocked.
    if (TakeoffWait(obs, first_layer_z_m)) return hold;
    if (!ColumnBlocked(p, first_layer_z_m)) {
      sim::Setpoint sp;
      sp.yaw_rad = obs.state.yaw_rad;
      sp.velocity_mps = Vec3(0, 0, std::min(speed_mps, config_.velocity_gain * (first_layer_z_m - p.z())));
      return sp;
    }
    escaping_ = true;
  }
  if (!escape_.VoxelOf(p)) return low ? std::optional<sim::Setpoint>(hold) : std::nullopt;
  const std::optional<Vec3> next = escape_.NextPoint(
      p, [&](int v) { return Passable(v); }, [&](int v) { return out(escape_.Centre(v)); },
      config_.escape_lookahead_voxels);
  if (!next) return low ? std::optional<sim::Setpoint>(hold) : std::nullopt;
  const double cap = std::min(speed_mps, config_.escape_speed_mps);
  Vec3 v = config_.velocity_gain * (*next - p);
  for (int a = 0; a < 3; ++a) v[a] = std::clamp(v[a], -cap, cap);
  sim::Setpoint sp;
  sp.yaw_rad = obs.state.yaw_rad;
  sp.velocity_mps = v;
  return sp;
}

std::optional<sim::Setpoint> CyclopsVehiclePlanner::Step(const sim::Observation& obs, int goal, double speed_mps) {
  if (auto sp = Escape(obs, speed_mps)) return sp;
  sim::Setpoint sp;
  sp.yaw_rad = obs.state.yaw_rad;
  const int start = lattice_->NearestCell(obs.state.position_m);
  if (config_.unseen_blocks && seen_[goal] == 0 && blocked_[goal] == 0) {
    // Not seen yet (ours): toward the reachable seen cell nearest to it, while that is progress.
    goal = NearestReachableCell(*lattice_, overlay_, start, goal);
    if (goal == start) return std::nullopt;
  }
  const std::optional<int> next = NextCell(*lattice_, overlay_, start, goal);
  if (!next) return std::nullopt;
  Vec3 v = config_.velocity_gain * (lattice_->Centre(*next) - obs.state.position_m);
  for (int a = 0; a < 3; ++a) v[a] = std::clamp(v[a], -speed_mps, speed_mps);
  sp.velocity_mps = v;
  return sp;
}

}  // namespace si::cyclops
