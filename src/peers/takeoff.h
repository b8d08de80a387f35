#pragma once
// The peers' take-off (issue 25): from the spawn up to the take-off altitude only through space the map
// knows free (the own depth images and, when the strategy shares maps, the peers' updates). The depth
// camera is fixed to the body looking forward (±half its vertical field of view), so it never sees the
// column right above the vehicle: unless that column is mapped free, the vehicle rises along what it has
// seen, out and up, facing the way so that the camera carves the space ahead; with no seen-free way up
// it turns once on the spot to look around (lifted within the voxel it stands in: the space it occupies), then rises as
// high as the seen-free space leads and looks again from there. After one full turn with no way to the staggered
// altitude, any safe voxel above the minimum altitude ends the take-off (a bounded goal); with none in reach it holds
// where it is (on the ground: never blind into unseen space) and keeps looking, a full turn at a time.
//
// Neighbours (spawns 1 m apart) are kept off: a voxel nearer to a peer's last reported position than
// the peer is now, and nearer than peer_gap_m, is not flown through, on the ground and in the air (half a
// voxel more, but straight above the vehicle).
// Obstacles below a voxel (the ground it rises from) do not bar it; obstacles beside and above within
// the map's clearance do.

#include <optional>
#include <string>
#include <vector>

#include "peers/frontier_map.h"
#include "sim/planner.h"

namespace si::peers {

struct TakeoffParams {
  double altitude_m = 3.0;      // the (staggered) goal: safe space at or above this height
  double min_altitude_m = 2.0;  // safe space starts here (the explorer's ViewpointConfig::min_altitude_m)
  double speed_mps = 2.0;
  double peer_gap_m = 2.0;
  double replan_period_s = 1.0;
  int max_expansions = 30000;
};

class Takeoff {
 public:
  explicit Takeoff(const TakeoffParams& params) : p_(params) {}
  // This tick's setpoint; none once the take-off is over (the explorer's own planning takes over).
  // `peers`: the recently heard peers' positions.
  std::optional<sim::Setpoint> Step(const FrontierMap& map, const sim::Observation& obs,
                                    const std::vector<Vec3>& peers);
  [[nodiscard]] bool done() const { return done_; }
  // A new goal altitude (a vehicle that hears nobody rises to its own altitude band).
  void set_altitude(double altitude_m) { p_.altitude_m = altitude_m; }
  [[nodiscard]] double altitude() const { return p_.altitude_m; }
  [[nodiscard]] std::string Status() const;

  // May a rising vehicle at `at_m` pass through `v`? (Known free, nothing occupied beside or above it
  // within the clearance, no nearer to a peer than the rule allows, not below the layer it started on.)
  [[nodiscard]] bool Passable(const FrontierMap& map, const VoxelIndex& v, const Vec3& at_m,
                              const std::vector<Vec3>& peers) const;

 private:
  enum class Mode { kPlan, kClimb, kRise, kLook, kWait };
  void Plan(const FrontierMap& map, const sim::Observation& obs, const std::vector<Vec3>& peers);
  [[nodiscard]] bool Reached(const FrontierMap& map, const Vec3& at_m) const;
  [[nodiscard]] bool PathAheadPassable(const FrontierMap& map, const Vec3& at_m, const std::vector<Vec3>& peers) const;
  sim::Setpoint Follow(const sim::Observation& obs);
  sim::Setpoint Look(const sim::Observation& obs);

  TakeoffParams p_;
  Mode mode_ = Mode::kPlan;
  bool done_ = false;
  bool relaxed_ = false;  // the goal is any safe voxel above the minimum altitude
  bool looked_ = false;   // a full turn since the last rise
  int lowest_layer_ = 0;  // the spawn's voxel layer: never below it
  bool started_ = false;
  double next_plan_s_ = 0.0;
  double turned_rad_ = 0.0;  // of the current look around
  double last_yaw_rad_ = 0.0;
  std::optional<Vec3> hold_m_;
  std::vector<Vec3> path_;
  std::size_t index_ = 0;
};

}  // namespace si::peers
