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
//
// The rooms: this class senses, hears, shares the map and the tours and dispatches each tick to the
// handler of its phase and role (coverage_phases.h). The state is coverage_vehicle_state.h; the team
// ledger (teammates heard, leader, tours given, lost teammates) coverage_team_ledger.h; view planning
// coverage_views.h; flying, holding, separation and aiming the pilot, coverage_pilot.h.

#include <string>
#include <vector>

#include "coverage/coverage_config.h"
#include "coverage/coverage_map.h"
#include "coverage/coverage_messages.h"
#include "coverage/coverage_vehicle_state.h"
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
  using Phase = CoveragePhase;

  CoveragePlanner(const CoverageConfig& config, std::string name, sim::NodeRole role);
  sim::PlannerOutput Tick(const sim::Observation& obs) override;

  [[nodiscard]] Phase phase() const { return vehicle_.phase; }
  [[nodiscard]] const CoverageMap* map() const { return vehicle_.map.get(); }
  [[nodiscard]] const std::vector<msg::Stop>& stops() const { return vehicle_.stops; }

 private:
  // The first tick: the map, home, the teams from the roster and the explorer's mapping route.
  void Start(const sim::Observation& obs);
  void HandleMessage(const sim::Message& m, sim::PlannerOutput& out);
  // The beacon every kBeaconPeriod_s; every tour_repeat_period_s, an explorer's map updates and tours
  // to its teammates in sight, and a teammate's map acknowledgement.
  void Share(sim::PlannerOutput& out);
  void Decide(const sim::Observation& obs, sim::PlannerOutput& out);
  // The phase and its progress, for the replay ("map 3/27", "tour view 2/9").
  [[nodiscard]] std::string Status() const;

  CoverageVehicle vehicle_;
  double last_beacon_s_ = -1e9;
  double last_share_s_ = -1e9;
};

}  // namespace si::coverage
