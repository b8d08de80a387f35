#include "coverage/coverage_pilot.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <map>

#include "coverage/coverage_vehicle_state.h"
#include "search/astar.h"

namespace si::coverage {
namespace {

constexpr double kCameraBelowBody_m = 0.3;
constexpr int kPocketExpansions = 1500;
constexpr int kEscapeVoxels = 4000;   // the escape search gives up after this many voxels
// The way home may be long and wind round the structure: its search may expand this many times the
// configured voxels, led by the (greedier) Manhattan distance.
constexpr int kHomeExpansionFactor = 4;
constexpr double kMinReplan_s = 0.2;  // a blocked path is searched again at most this often  // the search back from a
                                      // goal, before the one from the start

// Every point of the segment (each quarter voxel) in a voxel clear of anything occupied.
bool SegmentClear(const CoverageMap& map, const Vec3& a, const Vec3& b) {
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.25)));
  for (int k = 0; k <= steps; ++k) {
    if (!map.ClearOfOccupied(map.voxels().IndexOf(a + (b - a) * (static_cast<double>(k) / steps)))) return false;
  }
  return true;
}

double Wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

}  // namespace

CoveragePilot::CoveragePilot(const CoverageVehicle& vehicle) : v_(vehicle) {
  search::SeparationConfig separation;
  separation.separation_m = vehicle.config.separation_m;
  separation.heard_within_s = kHeardRecently_s;
  separation_ = search::SeparationKeeper(separation);
}

bool CoveragePilot::FlyTo(const Vec3& goal, double speed_mps, sim::PlannerOutput& out, double tolerance_m) {
  if ((goal - v_.position_m).norm() < tolerance_m) {
    out.setpoint = sim::Setpoint::HoldAt(goal, v_.yaw_rad);
    return true;
  }
  // A new plan for a new goal, when the way ahead is no longer flyable (the map grew), and now and then
  // for a shorter way through what was mapped since; after a failed search, not before a period.
  const bool new_goal = (goal - path_goal_m_).norm() > 0.3;
  // After failed searches, each retry waits one period longer (a goal out of reach costs a whole
  // search each time).
  const bool due = v_.now_s - last_plan_s_ >= v_.config.replan_period_s * (1.0 + std::min(failed_plans_, 4));
  const bool stale = v_.now_s - last_plan_s_ >= 10.0 * v_.config.replan_period_s;
  // The way ahead is checked every tick (the map grows faster than a period at mapping speed): a
  // blocked one is planned again at once, or held on until the search may run again.
  const bool blocked = !path_.empty() && !PathAheadFlyable();
  if (blocked && !due && v_.now_s - last_plan_s_ < kMinReplan_s) {
    Hold(out);
    return false;
  }
  // An escape ends where flyable space begins: from there the way to the goal.
  const bool escaped = escaping_ && v_.map->Flyable(v_.map->voxels().IndexOf(v_.position_m));
  if (new_goal || (path_.empty() && due) || blocked || escaped || (!path_.empty() && stale)) {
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

std::optional<VoxelIndex> CoveragePilot::NearestFlyable(const Vec3& p, int radius, bool relaxed) const {
  const map::VoxelMap& m = v_.map->voxels();
  const VoxelIndex c = m.IndexOf(p);
  if (v_.map->Flyable(c, relaxed)) return c;
  std::optional<VoxelIndex> best;
  double best_d = 1e18;
  for (int dz = -radius; dz <= radius; ++dz) {
    for (int dy = -radius; dy <= radius; ++dy) {
      for (int dx = -radius; dx <= radius; ++dx) {
        const VoxelIndex v = c + VoxelIndex{dx, dy, dz};
        if (!v_.map->Flyable(v, relaxed)) continue;
        const double d = (m.CenterOf(v) - p).squaredNorm();
        if (d < best_d) {
          best_d = d;
          best = v;
        }
      }
    }
  }
  return best;
}

bool CoveragePilot::SearchWay(const VoxelIndex& start, const VoxelIndex& target, const Vec3& goal, bool any_descent,
                              bool way_home, std::vector<Vec3>* way) const {
  const map::VoxelMap& m = v_.map->voxels();
  std::vector<VoxelIndex> obstacles;
  for (const auto& [name, o] : v_.team.others) {
    if (v_.now_s - o.heard_s > kHeardRecently_s) continue;
    const VoxelIndex v = m.IndexOf(o.position_m);
    obstacles.push_back(v);
    for (const VoxelIndex& d : map::FaceNeighbours()) obstacles.push_back(v + d);
  }
  const VoxelIndex d = m.dims();
  search::GridView view{{{0, 0, 0}, {d.x - 1, d.y - 1, d.z - 1}},
                        [this, any_descent](const VoxelIndex& v) { return !v_.map->Flyable(v, any_descent); }};
  // The search back from the goal takes each step the other way round.
  search::GridView back = view;
  if (!any_descent) {
    view.step_blocked = [this](const VoxelIndex& a, const VoxelIndex& b) { return !v_.map->StepFlyable(a, b); };
    back.step_blocked = [this](const VoxelIndex& a, const VoxelIndex& b) { return !v_.map->StepFlyable(b, a); };
  }
  // First a small search back from the goal: a goal in a pocket cut off from the start (behind unseen
  // space, say) is known unreachable once that search runs out of voxels, where the search from the
  // start would spend its whole budget; a goal near the start is found at once.
  search::AStarConfig small = v_.config.astar;
  small.max_expansions = std::min(v_.config.astar.max_expansions, kPocketExpansions);
  search::AStarResult r = search::FindPath(back, target, start, obstacles, small);
  if (r.status == search::SearchStatus::kFound) {
    std::reverse(r.path.begin(), r.path.end());
  } else if (r.status != search::SearchStatus::kNoPath) {  // its budget spent, or an end blocked as a goal
    search::AStarConfig config = v_.config.astar;
    if (way_home) {
      config.max_expansions *= kHomeExpansionFactor;
      config.heuristic = search::AStarHeuristic::kManhattan;
    }
    r = search::FindPath(view, start, target, obstacles, config);
  }
  if (r.status != search::SearchStatus::kFound) return false;
  // Shortcut the voxel path where a straight segment stays in flyable space.
  std::vector<Vec3> points;
  for (const VoxelIndex& v : r.path) points.push_back(m.CenterOf(v));
  if (v_.map->Flyable(target, any_descent) && m.IndexOf(goal) == target) points.back() = goal;
  way->clear();
  Vec3 anchor = v_.position_m;
  std::size_t i = 0;
  while (i < points.size()) {
    std::size_t j = points.size() - 1;
    while (j > i && !v_.map->SegmentFlyable(anchor, points[j], any_descent)) --j;
    way->push_back(points[j]);
    anchor = points[j];
    i = j + 1;
  }
  return !way->empty();
}

bool CoveragePilot::PlanPath(const Vec3& goal) {
  last_plan_s_ = v_.now_s;
  path_goal_m_ = goal;
  const int relax_after = v_.config.far_descent_failed_plans;
  any_descent_ = relax_after > 0 && failed_plans_ >= relax_after;
  const std::optional<VoxelIndex> start = NearestFlyable(v_.position_m, 2, any_descent_);
  const std::optional<VoxelIndex> target = NearestFlyable(goal, 2, any_descent_);
  escaping_ = false;
  if (!target) return false;
  if (!start) return PlanEscape();
  path_i_ = 0;
  if (!SearchWay(*start, *target, goal, any_descent_, v_.phase == CoveragePhase::kHome, &path_)) {
    path_.clear();
    return false;
  }
  return true;
}

std::optional<double> CoveragePilot::WayLength_m(const Vec3& goal) const {
  const std::optional<VoxelIndex> start = NearestFlyable(v_.position_m, 2);
  const std::optional<VoxelIndex> target = NearestFlyable(goal, 2);
  std::vector<Vec3> way;
  if (!start || !target || !SearchWay(*start, *target, goal, false, true, &way)) return {};
  double length_m = 0.0;
  Vec3 from = v_.position_m;
  for (const Vec3& p : way) {
    length_m += (p - from).norm();
    from = p;
  }
  return length_m;
}

bool CoveragePilot::PlanEscape() {
  const map::VoxelMap& m = v_.map->voxels();
  const VoxelIndex from = m.IndexOf(v_.position_m);
  std::map<VoxelIndex, VoxelIndex> parent{{from, from}};
  std::deque<VoxelIndex> open{from};
  while (!open.empty() && parent.size() < static_cast<std::size_t>(kEscapeVoxels)) {
    const VoxelIndex c = open.front();
    open.pop_front();
    if (v_.map->Flyable(c)) {
      path_.clear();
      for (VoxelIndex k = c; !(k == from); k = parent.at(k)) path_.push_back(m.CenterOf(k));
      std::reverse(path_.begin(), path_.end());
      path_i_ = 0;
      escaping_ = !path_.empty();
      return escaping_;
    }
    for (const VoxelIndex& d : map::FaceNeighbours()) {
      const VoxelIndex n = c + d;
      if (parent.count(n) == 0 && v_.map->ClearOfOccupied(n)) {
        parent.emplace(n, c);
        open.push_back(n);
      }
    }
  }
  return false;
}

bool CoveragePilot::PathAheadFlyable() const {
  Vec3 from = v_.position_m;
  for (std::size_t k = path_i_; k < path_.size() && k < path_i_ + 3; ++k) {
    // The vehicle's own voxel may be near an obstacle it is leaving: the leg it is on is checked from
    // a voxel and a half ahead of it (a path of one straight leg must be checked too: a wall mapped
    // since may stand across it).
    Vec3 a = from;
    if (k == path_i_) {
      const Vec3 leg = path_[k] - from;
      const double skip = 1.5 * v_.config.voxel_size_m;
      if (leg.norm() <= skip) {
        from = path_[k];
        continue;
      }
      a = from + leg.normalized() * skip;
    }
    if (escaping_ ? !SegmentClear(*v_.map, a, path_[k]) : !v_.map->SegmentFlyable(a, path_[k], any_descent_))
      return false;
    from = path_[k];
  }
  return true;
}

void CoveragePilot::Follow(double speed_mps, sim::PlannerOutput& out) {
  while (path_i_ + 1 < path_.size() && (path_[path_i_] - v_.position_m).norm() < 1.0) ++path_i_;
  const Vec3 target = path_[path_i_];
  const Vec3 to = target - v_.position_m;
  const double distance = to.norm();
  double remaining = distance;
  for (std::size_t k = path_i_ + 1; k < path_.size(); ++k) remaining += (path_[k] - path_[k - 1]).norm();
  sim::Setpoint s;
  s.yaw_rad = v_.yaw_rad;
  if (remaining < 1.5 || distance < 1e-6) {
    s.position_m = path_.back();  // the last metre on a position setpoint
    out.setpoint = s;
    return;
  }
  // An escape goes through space nobody has seen: slowly, as a take-off through it.
  if (escaping_) speed_mps = std::min(speed_mps, v_.config.takeoff_slow_climb_mps);
  double v = std::min(speed_mps, std::sqrt(2.0 * v_.config.braking_mps2 * remaining));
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

bool CoveragePilot::KeepSeparation(sim::PlannerOutput& out) {
  if (!out.setpoint || v_.phase == CoveragePhase::kWait || v_.phase == CoveragePhase::kTakeoff) {
    separation_.Reset();
    return false;
  }
  const bool velocity_mode = out.setpoint->position_m.norm() < 0.01;
  const Vec3 heading = velocity_mode ? out.setpoint->velocity_mps : Vec3(out.setpoint->position_m - v_.position_m);
  const double yaw = out.setpoint->yaw_rad;
  std::vector<search::Neighbour> neighbours;
  // Homes are stacked (spawns may stand 1 m apart): on its way home a vehicle keeps from one idling at
  // home only the take-off column's clearance, sideways or in height, not the separation in flight; so
  // too, within the separation of its own home, from one on its own way home.
  const bool homing = v_.phase == CoveragePhase::kHome || v_.phase == CoveragePhase::kIdle;
  const bool landing = homing && (v_.position_m - v_.home_m).norm() < v_.config.separation_m;
  for (const auto& [name, o] : v_.team.others) {
    const bool idle = o.phase == static_cast<std::uint8_t>(CoveragePhase::kIdle);
    const bool other_homing = o.phase == static_cast<std::uint8_t>(CoveragePhase::kHome);
    if ((homing && idle) || (landing && other_homing)) {
      const Vec3 d = o.position_m - v_.position_m;
      if (d.head<2>().norm() >= v_.config.takeoff_clearance_m || std::abs(d.z()) >= v_.config.takeoff_vertical_gap_m)
        continue;
    }
    const auto it = v_.team.roster_index_of.find(name);
    if (it != v_.team.roster_index_of.end())
      neighbours.push_back({it->second, o.position_m, o.velocity_mps, o.heard_s});
  }
  const search::SeparationAction action =
      separation_.Decide(v_.now_s, v_.position_m, heading, v_.roster_index, neighbours,
                         [&](const Vec3& a, const Vec3& b) { return v_.map->SegmentFlyable(a, b); });
  if (action.kind == search::SeparationAction::Kind::kBackAway) {
    sim::Setpoint s;
    s.position_m = Vec3::Zero();
    s.velocity_mps = action.velocity_mps;
    s.yaw_rad = yaw;
    out.setpoint = s;
    return true;
  }
  if (action.kind == search::SeparationAction::Kind::kHold) {
    Hold(out);
    out.setpoint->yaw_rad = yaw;
  }
  return false;
}

void CoveragePilot::Hold(sim::PlannerOutput& out) {
  if (!hold_m_ || (*hold_m_ - v_.position_m).norm() > 1.0) hold_m_ = v_.position_m;
  held_ = true;
  out.setpoint = sim::Setpoint::HoldAt(*hold_m_, v_.yaw_rad);
}

CoveragePilot::AimAngles CoveragePilot::AimAt(const Vec3& target_m) const {
  const Vec3 d = target_m - (v_.position_m - Vec3(0, 0, kCameraBelowBody_m));
  const double horizontal = std::hypot(d.x(), d.y());
  AimAngles a;
  a.pitch_rad = std::clamp(std::atan2(-d.z(), horizontal), -kGimbalPitchLimit_rad, kGimbalPitchLimit_rad);
  if (horizontal > 0.3) a.body_yaw_rad = std::atan2(d.y(), d.x());
  return a;
}

void CoveragePilot::Aim(const Vec3& target_m, sim::PlannerOutput& out) const {
  const AimAngles a = AimAt(target_m);
  sim::GimbalCommand g;
  g.pitch = a.pitch_rad;
  g.yaw = 0.0;
  out.gimbal = g;
  if (out.setpoint && a.body_yaw_rad) out.setpoint->yaw_rad = *a.body_yaw_rad;
}

bool CoveragePilot::Aimed(const Vec3& target_m, const sim::Observation& obs) const {
  const AimAngles a = AimAt(target_m);
  const double yaw_error = a.body_yaw_rad ? Wrap(*a.body_yaw_rad - v_.yaw_rad) : 0.0;
  return std::abs(yaw_error) < v_.config.aim_tolerance_rad &&
         std::abs(obs.gimbal.pitch_rad - a.pitch_rad) < v_.config.aim_tolerance_rad &&
         std::abs(obs.gimbal.yaw_rad) < v_.config.aim_tolerance_rad;
}

}  // namespace si::coverage
