#pragma once
// The `caric` UAV planners (docs/caric-rules.md §16.3-§16.7): one class for both roles, since the
// photographer does what the explorer does inside a region, only with a map it receives instead of
// one it senses.
//  - Explorer: maps with its lidar (global map + one submap per box of its team), shares the occupied
//    voxels with its followers, transfers to each box's entry voxel, maps the bottom layer of every
//    photographer region and commands that photographer, inspects its own (last) region one layer in
//    every `layer_stride`, waits for the team, moves on; returns home after the last box.
//  - Photographer: follows its explorer, waits in the entry column, inspects its region when
//    commanded, reports done, waits, follows on, returns home.
// Both broadcast MotionIntent and PositionReport at 10 Hz and plan around the others' voxels.
//
// The rooms: this class senses, hears, shares the map (map::MapShareTracker), keeps separation and
// dispatches each tick to the handler of its phase and role (caric_phases.h). The state is
// caric_vehicle_state.h; phase entry and shared work caric_transitions.h; path following and aiming
// caric_motion.h; the explorer's record of its team caric_team_ledger.h.

#include <optional>
#include <string>

#include "caric/caric_config.h"
#include "caric/caric_vehicle_state.h"
#include "map/map_update.h"
#include "search/separation.h"
#include "sim/planner.h"

namespace si::caric {

class CaricVehiclePlanner final : public sim::Planner {
 public:
  using Phase = CaricPhase;

  CaricVehiclePlanner(const CaricConfig& config, std::string name, sim::NodeRole role);
  sim::PlannerOutput Tick(const sim::Observation& observation) override;

  [[nodiscard]] Phase phase() const { return vehicle_.phase; }
  [[nodiscard]] std::size_t box() const { return vehicle_.box; }
  [[nodiscard]] const map::MapSet* maps() const { return vehicle_.maps.get(); }
  [[nodiscard]] const CaricVehicle& state() const { return vehicle_; }

 private:
  void Start(const sim::Observation& obs);
  void HandleMessage(const sim::Message& m, const sim::Observation& obs, sim::PlannerOutput& out);
  // Explorer: maps its scans, sends followers the map they lack and the commands they have not
  // acknowledged. Follower: acknowledges the map it has.
  void MapAndShare(const sim::Observation& obs, sim::PlannerOutput& out);
  void Decide(const sim::Observation& obs, sim::PlannerOutput& out);
  // config.separation_m > 0: search::SeparationKeeper over the others' position reports, ranked by
  // role and name (search/priority.h).
  void KeepSeparation(sim::PlannerOutput& out);
  // After a separation hold of separation_hold_max_s: the path is dropped (a layer task's goal voxel
  // counted visited) so that the phase plans another.
  void DropHeldGoal();
  // PositionReport and MotionIntent every intent_period_s.
  void Broadcast(const sim::Observation& obs, sim::PlannerOutput& out);
  // The phase, the box and the goal of the path, for the replay ("inspect box 2/3 to (75, 50, 31)").
  [[nodiscard]] std::string Status() const;

  CaricVehicle vehicle_;
  bool started_ = false;
  map::MapShareTracker share_;  // explorer: what each follower has of its map
  double last_share_s_ = -1e9;
  double last_intent_s_ = -1e9;
  search::SeparationKeeper separation_;
  std::optional<Vec3> separation_hold_m_;  // where a hold for separation began
  double separation_hold_since_s_ = 0.0;
};

}  // namespace si::caric
