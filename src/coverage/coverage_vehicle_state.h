#pragma once
// The state a `coverage` vehicle planner keeps, shared by its rooms (coverage_planner.h lists them):
// who it is, where it is, its map, where the mission stands (phase, mapping route, views, tour), what
// it has of its explorer's plan, the GCS it has heard, its team ledger and its pilot. Plain data with
// the queries every room asks; the rooms are free functions over it.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "coverage/coverage_config.h"
#include "coverage/coverage_map.h"
#include "coverage/coverage_messages.h"
#include "coverage/coverage_pilot.h"
#include "coverage/coverage_team_ledger.h"
#include "coverage/coverage_views.h"
#include "coverage/mapping_route.h"
#include "sim/planner.h"
#include "world/oriented_box.h"

namespace si::coverage {

// The phases (coverage_planner.h: who goes through which; coverage_phases.h: their handlers). Beacons
// carry them as their number.
enum class CoveragePhase : std::uint8_t {
  kStart,
  kWait,
  kTakeoff,
  kMap,
  kPlan,
  kDeliver,
  kTour,
  kHome,
  kIdle,
  kUpload,
  kFollow,
  kProbe  // an explorer out of views takes its lidar to the map's frontiers (frontier_probe.h)
};

inline constexpr double kHeardRecently_s = 1.5;
inline constexpr double kHomeWayPeriod_s = 5.0;
inline constexpr double kGimbalPitchLimit_rad = 80.0 * kPi / 180.0;
inline constexpr std::uint16_t kWorthSharing = 6;  // an explorer with this many views left has some to share
inline constexpr std::uint8_t kNoLeader = msg::Beacon::kNone;

// An explorer in one of these phases has not made its final plan yet.
[[nodiscard]] bool Mapping(CoveragePhase p);

struct CoverageVehicle {
  CoverageVehicle(const CoverageConfig& config_in, std::string name_in, sim::NodeRole role_in)
      : config(config_in), name(std::move(name_in)), role(role_in) {}
  // The pilot keeps a reference to the vehicle it flies.
  CoverageVehicle(const CoverageVehicle&) = delete;
  CoverageVehicle& operator=(const CoverageVehicle&) = delete;

  // Identity and own state.
  CoverageConfig config;
  std::string name;
  sim::NodeRole role;
  std::size_t roster_index = 0;
  double now_s = 0.0;
  double last_tick_s = 0.0;
  double mission_time_s = 0.0;
  double time_limit_s = 0.0;
  Vec3 position_m = Vec3::Zero();
  Vec3 velocity_mps = Vec3::Zero();
  double yaw_rad = 0.0;
  double d1_m = 7.36;  // the depth of q_res = 1 for a frontal view
  Vec3 start_m = Vec3::Zero();
  Vec3 home_m = Vec3::Zero();

  // The boxes and the map.
  std::vector<OrientedBox> boxes;
  std::unique_ptr<CoverageMap> map;

  // Where the mission stands.
  CoveragePhase phase = CoveragePhase::kStart;
  double phase_started_s = 0.0;
  bool out_of_time = false;  // on the way home because the time is up
  std::optional<Vec3> idle_at_m;  // its home was out of reach (home_max_s): it idles here instead
  bool backed_away = false;       // the last tick backed away from a vehicle too close
  // The way home through the map as the pilot would fly it, searched every kHomeWayPeriod_s while
  // airborne (the last length found is kept while a search finds none).
  std::optional<double> home_way_m;
  double home_way_searched_s = -1e9;
  double home_nearest_m = 1e18;  // on the way home: the nearest it has come, and when it last came nearer
  double home_progress_s = 0.0;

  // Explorer: mapping and planning.
  std::vector<BoxCluster> clusters;  // its own clusters
  std::vector<Vec3> route;           // the mapping loops
  std::size_t route_i = 0;
  std::vector<std::size_t> loop_ends;  // route index after each loop
  Vec3 look_at_m = Vec3::Zero();
  bool early_planned = false;
  bool final_plan = false;     // the plan being delivered is the last one
  bool final_planned = false;  // a final plan has been made
  double last_view_plan_s = -1e9;
  PlannedViews views;
  // Probing (kProbe): where it is headed, since when, the places probed so far, and whether no frontier
  // worth it was left within reach.
  std::optional<Vec3> probe_goal_m;
  double probe_leg_max_s = 0.0;
  std::vector<Vec3> probed_m;
  bool probes_exhausted = false;

  // The tour.
  std::vector<msg::Stop> stops;
  std::size_t stop_i = 0;
  double stop_started_s = 0.0;
  std::optional<double> dwell_since_s;
  double tour_time_s = 0.0;  // time spent touring, and views reached or given up: its own pace
  std::size_t tour_views = 0;

  // Photographer (and an explorer helping another): what it has of its explorer's plan.
  std::uint32_t map_acknowledged = 0;
  bool have_tour = false;
  std::uint32_t last_tour_id = 0;       // the newest tour applied to stops
  std::uint32_t applied_done = 0;       // views done when it was applied
  std::uint32_t first_map_entries = 0;  // the map the first tour was planned on
  Vec3 follow_goal_m = Vec3::Constant(1e18);

  // The take-off (coverage_takeoff.h).
  bool climbing = false;  // off the ground, in its climb column
  double climb_began_s = 0.0;
  const char* takeoff_blocker = nullptr;  // why it is still on the ground (for the status line)

  // The GCS.
  std::string gcs_name;
  double gcs_heard_s = -1e9;           // the last time a GCS beacon came in: the last upload
  std::vector<Vec3> gcs_heard_points;  // where this vehicle has heard it from (kHeardPointSpacing_m apart)
  Vec3 upload_goal_m = Vec3::Zero();   // the nearest of them, for an upload visit

  CoverageTeamLedger team;
  CoveragePilot pilot{*this};  // last: it reads the config when constructed

  [[nodiscard]] bool IsExplorer() const { return role == sim::NodeRole::kExplorer; }
  // In one of the phases that fly.
  [[nodiscard]] bool Airborne() const;
  // The way home (the longer of the straight line and home_way_m) would leave less than the home margin.
  [[nodiscard]] bool TimeToGoHome(const sim::Observation& obs) const;
  // Whether the way home could decide TimeToGoHome soon: the straight line, twice as long, would (the
  // way home's search, costly, runs only then).
  [[nodiscard]] bool HomeWayMatters(const sim::Observation& obs) const;
};

// Enters phase `p`: its clock starts, the path and the failed searches are dropped, and on a tour the
// current view's clock starts again.
void EnterPhase(CoverageVehicle& v, CoveragePhase p);

}  // namespace si::coverage
