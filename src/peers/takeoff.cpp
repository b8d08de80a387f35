#include "peers/takeoff.h"

#include <algorithm>
#include <cmath>

#include "peers/free_space_search.h"
#include "peers/viewpoints.h"

namespace si::peers {

bool Takeoff::Passable(const FrontierMap& map, const VoxelIndex& v, const Vec3& at_m,
                       const std::vector<Vec3>& peers) const {
  if (!map.InBounds(v) || v.z < lowest_layer_ || map.At(v) != VoxelState::kFree) return false;
  if (map.NearOccupied(v)) {
    const int r = map.clearance_voxels();
    for (int dz = -r; dz <= r; ++dz) {
      if (v.z + dz <= lowest_layer_) continue;  // the ground it rises from
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          if (map.At(v + VoxelIndex{dx, dy, dz}) == VoxelState::kOccupied) return false;
        }
      }
    }
  }
  // Half a voxel more than the rule asks (the way between voxel centres passes nearer than they are),
  // except straight above the vehicle, where rising takes it away from a neighbour at its level.
  const Vec3 c = map.Center(v);
  const VoxelIndex at = map.IndexOf(at_m);
  const double margin_m = v.x == at.x && v.y == at.y ? 0.0 : 0.5 * map.voxel_size_m();
  for (const Vec3& q : peers) {
    if ((c - q).norm() < std::min(p_.peer_gap_m, (at_m - q).norm()) + margin_m) return false;
  }
  return true;
}

bool Takeoff::Reached(const FrontierMap& map, const Vec3& at_m) const {
  const double goal_z = relaxed_ ? p_.min_altitude_m : p_.altitude_m;
  return at_m.z() >= goal_z - 0.3 && SafeVoxel(map, map.IndexOf(at_m), p_.min_altitude_m, false);
}

bool Takeoff::PathAheadPassable(const FrontierMap& map, const Vec3& at_m, const std::vector<Vec3>& peers) const {
  for (std::size_t i = index_; i < path_.size() && i < index_ + 3; ++i) {
    if (!Passable(map, map.IndexOf(path_[i]), at_m, peers)) return false;
  }
  return true;
}

void Takeoff::Plan(const FrontierMap& map, const sim::Observation& obs, const std::vector<Vec3>& peers) {
  next_plan_s_ = obs.time_s + p_.replan_period_s;
  const Vec3 at = obs.state.position_m;
  const VoxelIndex start = map.IndexOf(at);
  const auto pass = [&](const VoxelIndex& v) { return Passable(map, v, at, peers); };
  const auto follow = [&](const std::vector<VoxelIndex>& way, Mode mode) {
    path_.clear();
    for (std::size_t i = 1; i < way.size(); ++i) path_.push_back(map.Center(way[i]));
    // Never below the height it stands at on its layer (the ground voxel's centre lies under the legs).
    for (Vec3& q : path_) q.z() = std::max(q.z(), at.z());
    index_ = 0;
    mode_ = path_.empty() ? Mode::kPlan : mode;
  };
  const double goal_z = relaxed_ ? p_.min_altitude_m : p_.altitude_m;
  const auto goal = [&](const VoxelIndex& v) {
    return map.Center(v).z() >= goal_z && SafeVoxel(map, v, p_.min_altitude_m, false);
  };
  std::vector<VoxelIndex> column{start};  // straight up, when the map knows that column free
  for (VoxelIndex v = start + VoxelIndex{0, 0, 1}; pass(v); v = v + VoxelIndex{0, 0, 1}) {
    column.push_back(v);
    if (goal(v)) {
      follow(column, Mode::kClimb);
      return;
    }
  }
  if (auto way = BreadthFirstPath(map, start, pass, goal, p_.max_expansions)) {
    follow(*way, Mode::kClimb);
    return;
  }
  if (mode_ == Mode::kLook) return;  // keep turning until it has seen all around
  // As high as the seen-free space leads; from there the camera sees higher.
  const VoxelIndex top = NearestReachable(map, start, pass, at + Vec3(0, 0, 100), p_.max_expansions);
  if (top.z > start.z) {
    if (auto way = BreadthFirstPath(
            map, start, pass, [&](const VoxelIndex& v) { return v == top; }, p_.max_expansions)) {
      follow(*way, Mode::kRise);
      looked_ = false;
      return;
    }
  }
  if (looked_ && !relaxed_) {
    relaxed_ = true;  // no seen-free way to the staggered altitude: safe space above the minimum will do
    Plan(map, obs, peers);
    return;
  }
  // Nothing higher in reach: look around (again), holding here.
  mode_ = Mode::kLook;
  turned_rad_ = 0.0;
  last_yaw_rad_ = obs.state.yaw_rad;
  hold_m_ = at;
  // On the spawn's voxel, up to near its top: the space it stands in (a camera mounted under the body
  // sees nothing from the ground).
  if (start.z == lowest_layer_) {
    hold_m_->z() = std::max(at.z(), map.Center(start).z() + 0.4 * map.voxel_size_m());
  }
}

sim::Setpoint Takeoff::Follow(const sim::Observation& obs) {
  const Vec3 at = obs.state.position_m;
  while (index_ + 1 < path_.size() && (path_[index_] - at).norm() < 0.7) ++index_;
  double yaw = obs.state.yaw_rad;  // facing the way ahead, so that the camera carves it
  for (std::size_t i = index_; i < path_.size(); ++i) {
    const Vec3 d = path_[i] - at;
    if (d.head<2>().norm() > 0.7) {
      yaw = std::atan2(d.y(), d.x());
      break;
    }
  }
  const Vec3 d = path_[index_] - at;
  if (index_ + 1 == path_.size()) {
    if (d.norm() < 0.3) mode_ = Mode::kPlan;  // there: plan again from what it sees now
    return sim::Setpoint::HoldAt(path_[index_], yaw);
  }
  sim::Setpoint s;
  s.velocity_mps = d.norm() > 1e-6 ? Vec3(d.normalized() * p_.speed_mps) : Vec3::Zero();
  s.yaw_rad = yaw;
  return s;
}

sim::Setpoint Takeoff::Look(const sim::Observation& obs) {
  turned_rad_ += std::abs(WrapAngle(obs.state.yaw_rad - last_yaw_rad_));
  last_yaw_rad_ = obs.state.yaw_rad;
  if (turned_rad_ >= 2 * kPi) {
    looked_ = true;
    mode_ = Mode::kPlan;
  }
  return sim::Setpoint::HoldAt(*hold_m_, WrapAngle(obs.state.yaw_rad + 2.0));
}

std::optional<sim::Setpoint> Takeoff::Step(const FrontierMap& map, const sim::Observation& obs,
                                           const std::vector<Vec3>& peers) {
  if (done_) return std::nullopt;
  const Vec3 at = obs.state.position_m;
  const VoxelIndex cur = map.IndexOf(at);
  if (!started_) {
    started_ = true;
    lowest_layer_ = cur.z;
    hold_m_ = at;
  }
  if (!map.InBounds(cur)) {
    // Outside the grid the explorer's planning assumes no structure (PlanPath): straight up.
    if (at.z() >= p_.altitude_m) done_ = true;
    if (done_) return std::nullopt;
    return sim::Setpoint::HoldAt(Vec3(hold_m_->x(), hold_m_->y(), p_.altitude_m + 0.5), obs.state.yaw_rad);
  }
  if (Reached(map, at)) {
    done_ = true;
    return std::nullopt;
  }
  const bool due = obs.time_s + 1e-9 >= next_plan_s_;
  const bool moving = mode_ == Mode::kClimb || mode_ == Mode::kRise;
  if (mode_ == Mode::kPlan || (due && mode_ == Mode::kLook) ||
      (moving && (due || !PathAheadPassable(map, at, peers)))) {
    Plan(map, obs, peers);
  }
  if (mode_ == Mode::kClimb || mode_ == Mode::kRise) return Follow(obs);
  if (mode_ == Mode::kLook) return Look(obs);
  return sim::Setpoint::HoldAt(at, obs.state.yaw_rad);
}

std::string Takeoff::Status() const {
  switch (mode_) {
    case Mode::kClimb:
      return relaxed_ ? "take-off: up to safe space" : "take-off: up through seen space";
    case Mode::kRise:
      return "take-off: rising as far as seen";
    case Mode::kLook:
      return "take-off: looking around";
    default:
      return "take-off";
  }
}

}  // namespace si::peers
