#pragma once
// The pilot of a `coverage` vehicle: flies it through the map's flyable voxels (A* from the vehicle to
// a goal, shortcut where straight segments stay flyable, replanned every replan_period_s), holds it
// still, keeps it apart from the others and aims its camera. It reads the vehicle (where it is, its
// map, the others heard) and keeps only its own path and holding state.

#include <cstddef>
#include <optional>
#include <vector>

#include "core/math.h"
#include "map/voxel_index.h"
#include "search/separation.h"
#include "sim/planner.h"

namespace si::coverage {

struct CoverageVehicle;

class CoveragePilot {
 public:
  explicit CoveragePilot(const CoverageVehicle& vehicle);

  // Flies toward `goal` through the map (A*, replanned every replan_period_s); true when there.
  bool FlyTo(const Vec3& goal, double speed_mps, sim::PlannerOutput& out, double tolerance_m = 0.6);
  // Holds still: at the point where this run of holding ticks began (a hold at each tick's own position
  // would let the vehicle creep on at its residual speed).
  void Hold(sim::PlannerOutput& out);
  // Within separation_m of another vehicle (its beacon extrapolated), search::SeparationKeeper's rules:
  // the later in the roster backs away (or holds), the earlier holds when heading for it. True when it
  // backed away.
  bool KeepSeparation(sim::PlannerOutput& out);
  // The camera aimed at a target: the body turned toward it (none when it is straight above or
  // below), the gimbal pitched to it within its limit, the gimbal yaw at 0.
  void Aim(const Vec3& target_m, sim::PlannerOutput& out) const;
  [[nodiscard]] bool Aimed(const Vec3& target_m, const sim::Observation& obs) const;

  // A tick begins: no hold yet. It ends: a run of holding ticks ends with a tick that did not hold.
  void BeginTick() { held_ = false; }
  void EndTick() {
    if (!held_) hold_m_.reset();
  }
  // The path is dropped: the next FlyTo plans one.
  void ClearPath() { path_.clear(); }
  // The length of the way home to `goal` the pilot would fly now (its search with the way home's budget,
  // without the relaxed descent, the path shortcut), or none when it finds none; the pilot's own path
  // is left as it is.
  [[nodiscard]] std::optional<double> WayLength_m(const Vec3& goal) const;
  // Searches that failed in a row for the current goal.
  [[nodiscard]] int failed_plans() const { return failed_plans_; }
  void ForgetFailedPlans() { failed_plans_ = 0; }

 private:
  struct AimAngles {
    double pitch_rad = 0.0;
    std::optional<double> body_yaw_rad;
  };
  [[nodiscard]] AimAngles AimAt(const Vec3& target_m) const;
  bool PlanPath(const Vec3& goal);
  // The flyable voxel nearest to p within `radius` (Chebyshev), p's own first.
  [[nodiscard]] std::optional<map::VoxelIndex> NearestFlyable(const Vec3& p, int radius, bool relaxed = false) const;
  // The way from `start` to `target` (the voxels nearest the vehicle and `goal`), shortcut; false when the
  // search finds none.
  // `way_home`: with the larger budget of the way home.
  bool SearchWay(const map::VoxelIndex& start, const map::VoxelIndex& target, const Vec3& goal, bool any_descent,
                 bool way_home, std::vector<Vec3>* way) const;
  // Outside flyable space with none within the start's reach (it climbed through space nobody has seen,
  // or the map grew around it): the shortest way back into it through voxels clear of anything occupied.
  bool PlanEscape();
  [[nodiscard]] bool PathAheadFlyable() const;
  void Follow(double speed_mps, sim::PlannerOutput& out);

  const CoverageVehicle& v_;
  std::vector<Vec3> path_;  // through flyable space, ending at path_goal_m_
  std::size_t path_i_ = 0;
  Vec3 path_goal_m_ = Vec3::Constant(1e18);
  double last_plan_s_ = -1e9;
  int failed_plans_ = 0;
  // The path may descend through unseen space, and a photographer fly unseen space far from the boxes
  // (far_descent_failed_plans searches failed).
  bool any_descent_ = false;
  bool escaping_ = false;       // the path is an escape (PlanEscape): flown slowly, checked clear of occupied
  std::optional<Vec3> hold_m_;  // where the current run of holding ticks holds
  bool held_ = false;           // this tick held
  search::SeparationKeeper separation_;
};

}  // namespace si::coverage
