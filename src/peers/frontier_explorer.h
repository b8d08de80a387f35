#pragma once
// The FUEL-like exploration core shared by `frontier`, `frontier-plus` and `racer-plus`: the three-state
// map fed by the own depth images and by peers' map updates, frontier clusters, one viewpoint each, a
// greedy + 2-opt tour, A* (search/astar.h) to the tour's first viewpoint; it stops (holds) when no
// frontier is left. Sees only its observations.
//
// The depth camera is fixed to the body (as on FUEL's and RACER's drones), so yaw is planned for it:
// along the way ahead while travelling, toward the cluster at the viewpoint. The path ahead is checked
// against the map every tick and replanned as soon as a newly mapped obstacle blocks it. The capture
// camera's gimbal is the peer's own choice (`gimbal`): straight ahead (a FUEL/RACER drone with the CARIC
// camera bolted on) or aimed at the nearest mapped surface within its reach.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "peers/frontier_clusters.h"
#include "peers/frontier_map.h"
#include "peers/peer_messages.h"
#include "peers/surface_aim.h"
#include "peers/takeoff.h"
#include "peers/viewpoints.h"
#include "search/astar.h"
#include "sim/planner.h"

namespace si::peers {

// Where the capture camera looks. kHeading: gimbal at zero, along the heading. kSurface: at the nearest
// occupied in-scope voxel of the own map within surface_range_m and the gimbal's reach.
enum class GimbalAim { kHeading, kSurface };

struct FrontierPlannerConfig {
  FrontierMapConfig map;
  ClusterConfig clusters;
  ViewpointConfig viewpoints;
  int depth_pixel_stride = 1;  // integrate every n-th pixel of every n-th row
  double cruise_speed_mps = 2.0;
  double takeoff_altitude_m = 3.0;
  double replan_period_s = 1.0;    // clusters, viewpoints and tour
  double arrival_radius_m = 1.0;   // at the viewpoint
  double approach_radius_m = 3.0;  // from here on: position control, facing the frontier
  double dwell_s = 0.5;            // looking at the cluster before leaving it
  double target_timeout_s = 40.0;  // a viewpoint not reached by then is given up (and its cluster dormant)
  int tour_max_viewpoints = 30;    // the tour covers the nearest ones
  int astar_max_expansions = 30000;
  int escape_max_expansions = 2000;  // out of the clearance zone (breadth-first)
  double share_period_s = 1.0;       // map updates
  double position_period_s = 0.2;    // position reports (collision avoidance between vehicles)
  double separation_m = 4.0;         // closer peers push this vehicle away
  double takeoff_stagger_m = 1.5;    // the i-th vehicle of the roster climbs i x this higher first
  // The take-off (takeoff.h) never flies nearer to a peer than this, unless it is nearer already.
  double takeoff_peer_gap_m = 2.0;
  // Nothing of the boxes seen yet and no known free voxel nearer them: the next approach goes to known
  // free space at least this far from every such dead end.
  double approach_stuck_radius_m = 5.0;
  // Ours: hearing no peer for this long, a vehicle cannot know where the others are. It then keeps to
  // its own altitude band (the i-th of the roster's vehicles the i-th slice, from the minimum altitude up
  // to the boxes' top, at least deaf_band_min_m thick, deaf_band_gap_m kept free between slices): targets
  // and paths only there (or in its own column, to get there), so that deaf vehicles never sweep through
  // the same space. 0: off.
  double deaf_after_s = 3.0;
  double deaf_band_min_m = 2.5;
  double deaf_band_gap_m = 1.0;
  // Ours (FUEL/RACER explore until the end): with this little of the mission left, stop and hold, so
  // that every drone ends still. 0: off.
  double end_hold_s = 8.0;
  std::size_t max_voxels_per_message = 20000;
  GimbalAim gimbal = GimbalAim::kHeading;
  double surface_range_m = 10.0;  // kSurface: surfaces farther away are not aimed at
  double surface_period_s = 0.5;  // kSurface: how often the nearest surface is searched again
  GimbalReach reach;
  int path_check_points = 4;  // path points ahead checked against the map every tick
};

// FUEL's single-vehicle parameters: 80 x 64 deg, 4.5 m depth; `Plus`: the lidar's 50 m range.
FrontierPlannerConfig FuelConfig();
FrontierPlannerConfig FuelPlusConfig();

class FrontierExplorer {
 public:
  explicit FrontierExplorer(const FrontierPlannerConfig& config, std::string name);

  // Integrates the observation (depth images, peers' map updates and positions), shares own updates.
  void Sense(const sim::Observation& obs, std::vector<sim::Message>& outbox);
  // Plans and commands (setpoint and gimbal). `prefer`: when set, only clusters it accepts are explored
  // while there are any.
  sim::PlannerOutput Act(const sim::Observation& obs, const std::function<bool(const FrontierCluster&)>& prefer);
  // What it does, for the replay: "hold", "to viewpoint (x, y, z)" or "dwell at (x, y, z)".
  [[nodiscard]] std::string Status() const;

  [[nodiscard]] const FrontierMap* map() const { return map_.get(); }
  [[nodiscard]] bool done() const { return done_; }
  [[nodiscard]] const std::map<std::string, Vec3>& peer_positions() const { return peer_positions_; }
  [[nodiscard]] const std::map<std::string, double>& peer_heard_s() const { return peer_heard_s_; }
  [[nodiscard]] const std::string& name() const { return name_; }

 private:
  struct Target {
    Viewpoint viewpoint;
    std::vector<VoxelIndex> cluster;
    Vec3 centroid_m = Vec3::Zero();
  };
  sim::PlannerOutput Fly(const sim::Observation& obs, const std::function<bool(const FrontierCluster&)>& prefer);
  // Up from the spawn through seen-free space (takeoff.h); none once it is over.
  std::optional<sim::Setpoint> TakeOff(const sim::Observation& obs);
  [[nodiscard]] sim::GimbalCommand AimGimbal(const sim::Observation& obs);
  // A voxel between the vehicle and the next path_check_points path points is no longer safe.
  [[nodiscard]] bool PathAheadBlocked(const Vec3& at_m) const;
  void Replan(const sim::Observation& obs, const std::function<bool(const FrontierCluster&)>& prefer);
  // Nothing of the boxes seen yet: the nearest point of the nearest box, to look into it from there.
  void ApproachBoxes(const sim::Observation& obs);
  // No frontier in reach while most of the boxes is unknown: the nearest unknown in-scope voxel away
  // from dead ends becomes the target (true), else false.
  bool ApproachUnknown(const sim::Observation& obs);
  bool PlanPath(const sim::Observation& obs);
  void DropTarget(bool make_dormant);
  sim::PlannerOutput Hold(const Vec3& at_m, double yaw_rad) const;
  // Hearing nobody (deaf_after_s): the altitude band [lo, hi] of world z it keeps to; none otherwise.
  [[nodiscard]] std::optional<std::pair<double, double>> DeafBand(const sim::Observation& obs) const;
  // Velocity away from peers nearer than separation_m (zero when none is).
  [[nodiscard]] Vec3 Separation(const sim::Observation& obs) const;

  FrontierPlannerConfig config_;
  std::string name_;
  std::unique_ptr<FrontierMap> map_;
  search::AStarConfig astar_;
  std::vector<MapChange> own_changes_;       // this vehicle's own sensing, in order
  std::map<std::string, std::size_t> sent_;  // per peer: own_changes_ already sent
  std::map<std::string, Vec3> peer_positions_;
  std::map<std::string, double> peer_heard_s_;
  std::optional<double> first_tick_s_;  // the first observation's time (hearing nobody counts from there)
  double next_share_s_ = 0.0;
  double next_position_s_ = 0.0;
  std::optional<Takeoff> takeoff_;
  double staggered_altitude_m_ = 0.0;  // the take-off's goal while peers are heard
  std::vector<Vec3> stuck_m_;  // dead ends of the approach to the boxes
  double next_replan_s_ = 0.0;
  double next_path_s_ = 0.0;
  bool airborne_ = false;
  bool done_ = false;
  std::optional<Vec3> hold_m_;
  double hold_yaw_rad_ = 0.0;
  std::optional<Target> target_;
  double dwell_since_s_ = -1.0;
  double target_since_s_ = 0.0;
  std::vector<Vec3> path_;
  std::size_t path_index_ = 0;
  std::optional<Vec3> surface_m_;
  double next_surface_s_ = 0.0;
  std::map<std::vector<VoxelIndex>, std::optional<Viewpoint>> viewpoint_cache_;
};

// The planner of `frontier` / `frontier-plus`.
class FrontierPlanner final : public sim::Planner {
 public:
  FrontierPlanner(const FrontierPlannerConfig& config, std::string name) : explorer_(config, std::move(name)) {}
  sim::PlannerOutput Tick(const sim::Observation& obs) override;

 private:
  FrontierExplorer explorer_;
};

}  // namespace si::peers
