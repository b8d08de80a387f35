#pragma once
// The `coverage` strategy's vehicle planner (explorers and photographers; the GCS runs an idle one).
//
// Teams, from the roster alone: photographer j (in roster order) joins explorer j mod E. Explorers
// share the box clusters (mapping_route.h), and each team inspects its explorer's clusters.
//   explorer:     Takeoff -> Map (loops around its clusters, camera on the structure)
//                 -> Plan (surface, views, set cover, one tour cut among the team)
//                 -> Deliver (to each teammate its tour and the map, flying to it if needed)
//                 -> Tour -> Home
//   photographer: Wait (on the ground until its explorer is heard) -> Takeoff -> Follow (its explorer,
//                 follow_distance_m away, until it has its tour and the map it was planned on)
//                 -> Tour -> Home
// While touring, a vehicle that has not heard the GCS (the GCS planner's beacon: a link, so an upload)
// for upload_period_s flies to the nearest place it has heard it from (Upload), then goes on.
// Everyone heads Home (above its spawn, stacked by roster index) when the way there would leave less
// than home_margin_s, and flies only through the map's flyable voxels (coverage_map.h).

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "coverage/coverage_config.h"
#include "coverage/coverage_map.h"
#include "coverage/coverage_messages.h"
#include "coverage/mapping_route.h"
#include "search/separation.h"
#include "sim/planner.h"

namespace si::coverage {

// The GCS: a beacon every second, so that the vehicles know when they are in its sight (and so upload).
class CoverageGcsPlanner final : public sim::Planner {
 public:
  [[nodiscard]] double TickPeriod_s() const override { return 1.0; }
  sim::PlannerOutput Tick(const sim::Observation& obs) override;
};

class CoveragePlanner final : public sim::Planner {
 public:
  enum class Phase : std::uint8_t {
    kStart, kWait, kTakeoff, kMap, kPlan, kDeliver, kTour, kHome, kIdle, kUpload, kFollow
  };

  CoveragePlanner(const CoverageConfig& config, std::string name, sim::NodeRole role);
  sim::PlannerOutput Tick(const sim::Observation& obs) override;

  [[nodiscard]] Phase phase() const { return phase_; }
  [[nodiscard]] const CoverageMap* map() const { return map_.get(); }
  [[nodiscard]] const std::vector<msg::Stop>& stops() const { return stops_; }

 private:
  struct Other {
    Vec3 position_m = Vec3::Zero();
    Vec3 velocity_mps = Vec3::Zero();
    double heard_s = -1e9;
    std::uint8_t phase = 0;
    std::uint16_t views_done = 0;
    std::uint16_t views_left = 0;
  };

  void Init(const sim::Observation& obs);
  // Appends a loop around each cluster to the mapping route (nearest first) and the clusters to its own.
  void AddToRoute(const std::vector<BoxCluster>& clusters);
  // An explorer takes on the boxes of explorer `lost_explorer` (index in explorers_), mapping them next.
  void Adopt(std::size_t lost_explorer);
  // A photographer out of views whose explorer fell silent nearby, or has nothing left, joins the
  // explorer with work it heard most recently.
  void ChooseLeader();
  [[nodiscard]] std::uint8_t LeaderIndex() const;  // the roster index of leader_ (Beacon::kNone: none)
  void HandleMessage(const sim::Message& m, sim::PlannerOutput& out);
  void Share(sim::PlannerOutput& out);
  void Decide(const sim::Observation& obs, sim::PlannerOutput& out);
  // New views of the surface mapped so far, with (re-planning) the views not yet done of those who share
  // the plan, shared among them: the explorer too once it has stopped mapping (`with_self`), and every
  // teammate (`everyone`, delivered by flying to it) or only those in sight.
  void PlanViews(bool with_self, bool everyone);
  // Its explorer was heard that recently, and maps or has views left to share.
  [[nodiscard]] bool LeaderHasWork(double heard_within_s) const;
  // The views of the surface mapped so far that no earlier plan covers (set cover); marks them covered.
  std::vector<msg::Stop> NewViews();
  // How many of the views handed to a teammate it has done, as last heard.
  [[nodiscard]] std::size_t ViewsDone(const std::string& member) const;
  // A tour that could not be delivered: the explorer flies its new views itself (after the final plan).
  void GiveUpDelivery(const std::string& member);
  // Flies toward `goal` through the map (A*, replanned every replan_period_s); true when there.
  bool FlyTo(const Vec3& goal, double speed_mps, sim::PlannerOutput& out, double tolerance_m = 0.6);
  bool PlanPath(const Vec3& goal);
  [[nodiscard]] bool PathAheadFlyable() const;
  void Follow(double speed_mps, sim::PlannerOutput& out);
  // Holds still: at the point where this run of holding ticks began (a hold at each tick's own position
  // would let the vehicle creep on at its residual speed).
  void Hold(sim::PlannerOutput& out);
  // Within separation_m of another vehicle (its beacon extrapolated), search::SeparationKeeper's rules:
  // the later in the roster backs away (or holds), the earlier holds when heading for it.
  void KeepSeparation(sim::PlannerOutput& out);
  // The camera aimed at a target: the body turned toward it (none when it is straight above or
  // below), the gimbal pitched to it within its limit, the gimbal yaw at 0.
  struct AimAngles {
    double pitch_rad = 0.0;
    std::optional<double> body_yaw_rad;
  };
  [[nodiscard]] AimAngles AimAt(const Vec3& target_m) const;
  void Aim(const Vec3& target_m, sim::PlannerOutput& out) const;
  [[nodiscard]] bool Aimed(const Vec3& target_m, const sim::Observation& obs) const;
  [[nodiscard]] bool TimeToGoHome(const sim::Observation& obs) const;
  [[nodiscard]] bool IsExplorer() const { return role_ == sim::NodeRole::kExplorer; }
  [[nodiscard]] std::vector<Vec3> OthersNear(double within_s) const;

  CoverageConfig config_;
  std::string name_;
  sim::NodeRole role_;
  Phase phase_ = Phase::kStart;
  double now_s_ = 0.0;
  Vec3 position_m_ = Vec3::Zero();
  Vec3 velocity_mps_ = Vec3::Zero();
  double yaw_rad_ = 0.0;

  std::unique_ptr<CoverageMap> map_;
  std::vector<OrientedBox> boxes_;
  std::size_t roster_index_ = 0;
  std::string leader_;  // photographer: its explorer; explorer: the one it helps once its own work is done
  std::vector<std::string> members_;  // explorer: its photographers
  std::vector<BoxCluster> clusters_;  // explorer: its own clusters
  std::vector<std::string> explorers_;                // in roster order
  std::vector<std::vector<BoxCluster>> shares_;      // every explorer's clusters
  std::set<std::size_t> adopted_;                     // lost explorers whose clusters this one took on
  std::uint8_t lost_leader_ = msg::Beacon::kNone;     // photographer: an explorer it left as lost
  double d1_m_ = 7.36;                // the depth of q_res = 1 for a frontal view
  Vec3 start_m_ = Vec3::Zero();
  Vec3 home_m_ = Vec3::Zero();

  std::vector<Vec3> route_;  // explorer: the mapping loops
  std::size_t route_i_ = 0;
  std::vector<std::size_t> loop_ends_;  // route_ index after each loop
  bool early_planned_ = false;
  bool final_plan_ = false;  // the plan being delivered is the last one
  bool final_planned_ = false;  // a final plan has been made
  std::uint32_t plans_ = 0;
  double last_view_plan_s_ = -1e9;
  std::vector<VoxelIndex> covered_;  // surface voxels earlier plans' views cover (sorted)
  std::vector<std::pair<Vec3, Vec3>> planned_views_;  // every view planned so far: position, aim point
  struct Reserved {
    msg::Stop stop;
    int gain = 0;  // surface voxels it sees that no other planned view does
  };
  std::vector<Reserved> reserve_;  // views of little new surface, best first, until there is time for them
  double tour_time_s_ = 0.0;       // time spent touring, and views reached or given up: its own pace
  std::size_t tour_views_ = 0;
  double last_tick_s_ = 0.0;
  double mission_time_s_ = 0.0;
  double time_limit_s_ = 0.0;
  Vec3 look_at_m_ = Vec3::Zero();
  Vec3 follow_goal_m_ = Vec3::Constant(1e18);
  std::optional<Vec3> hold_m_;  // where the current run of holding ticks holds
  bool held_ = false;           // this tick held
  search::SeparationKeeper separation_;

  std::vector<Vec3> path_;  // through flyable space, ending at path_goal_m_
  std::size_t path_i_ = 0;
  Vec3 path_goal_m_ = Vec3::Constant(1e18);
  double last_plan_s_ = -1e9;
  int failed_plans_ = 0;

  std::vector<msg::Stop> stops_;
  std::size_t stop_i_ = 0;
  double stop_started_s_ = 0.0;
  std::optional<double> dwell_since_s_;
  double phase_started_s_ = 0.0;
  bool out_of_time_ = false;  // on the way home because the time is up

  std::string gcs_name_;
  double gcs_heard_s_ = -1e9;            // the last time a GCS beacon came in: the last upload
  std::vector<Vec3> gcs_heard_points_;  // where this vehicle has heard it from (kHeardPointSpacing_m apart)
  Vec3 upload_goal_m_ = Vec3::Zero();    // the nearest of them, for an upload visit
  std::map<std::string, Other> others_;
  std::map<std::string, std::size_t> roster_index_of_;
  double last_beacon_s_ = -1e9;
  double last_share_s_ = -1e9;
  // explorer
  map::MapShareTracker share_;
  std::map<std::string, msg::Tour> tours_;  // to each member, until acknowledged
  // Each member's views as it holds them (its tours as acknowledged, applied as it applied them).
  std::map<std::string, std::vector<msg::Stop>> given_;
  std::map<std::string, bool> taken_over_;               // members whose rest this explorer flies
  void TakeOverLostTeammates();
  // photographer
  std::uint32_t map_acknowledged_ = 0;
  bool have_tour_ = false;
  std::uint32_t last_tour_id_ = 0;      // the newest tour applied to stops_
  std::uint32_t applied_done_ = 0;      // views done when it was applied
  std::uint32_t first_map_entries_ = 0;  // the map the first tour was planned on
};

}  // namespace si::coverage
