#pragma once
// The planners of `cyclops`, the CDC 2023 CARIC winner re-implemented clean-room from its description
// (shared/docs/peers/cyclops.md): the GCS broadcasts the lattice and relays blocked lists; explorers fly
// a fixed route while their lidar blocks lattice cells, then tour; photographers wait for a blocked list,
// then tour. A tour: the viewpoints of the surface cells, split round-robin among the drones in sight,
// flown cell by cell on the lattice with the camera on the nearest viewpoint's normal. Each planner sees
// only its observation.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "cyclops/cyclops_config.h"
#include "cyclops/cyclops_messages.h"
#include "cyclops/escape_map.h"
#include "cyclops/lattice.h"
#include "sim/lidar.h"
#include "sim/planner.h"

namespace si::cyclops {

class CyclopsGcsPlanner final : public sim::Planner {
 public:
  explicit CyclopsGcsPlanner(const CyclopsConfig& config) : config_(config) {}
  sim::PlannerOutput Tick(const sim::Observation& obs) override;

 private:
  CyclopsConfig config_;
  std::vector<Vec3> heard_m_;  // positions heard before the lattice was set: the spawns around the GCS
  std::optional<LatticeDef> lattice_;
  std::optional<msg::BlockedList> newest_;  // the newest list heard from an explorer
  double next_send_s_ = 0.0;
};

class CyclopsVehiclePlanner final : public sim::Planner {
 public:
  CyclopsVehiclePlanner(const CyclopsConfig& config, std::string name, sim::NodeRole role);
  sim::PlannerOutput Tick(const sim::Observation& obs) override;

 private:
  enum class Phase { kWaitLattice, kMapping, kWaitMap, kTouring, kHome };
  struct Peer {
    Vec3 position_m = Vec3::Zero();
    double heard_s = -1e9;
  };

  void ReadInbox(const sim::Observation& obs);
  void AdoptLattice(const LatticeDef& def);
  void Block(const LatticeDef& def, const std::vector<std::uint32_t>& cells);
  void MarkSeen(const LatticeDef& def, const std::vector<std::uint32_t>& cells);
  void MarkSeen(int cell);
  // `cell` of lattice `def` on this drone's lattice (set); none when outside it.
  [[nodiscard]] std::optional<int> OwnCell(const LatticeDef& def, std::uint32_t cell) const;
  void Integrate(const sim::Observation& obs);
  void AddSilentRays(const sim::LidarScan& scan);
  // This tick's overlay_ of blocked_, unseen cells and the drones in sight (relaxed_from_: see there).
  void BuildOverlay(const sim::Observation& obs);
  // One tick of a phase: the setpoint into `out`; true when no lattice step toward anything was found.
  bool MapStep(const sim::Observation& obs, sim::PlannerOutput& out);
  bool TourStep(const sim::Observation& obs, sim::PlannerOutput& out);
  bool HomeStep(const sim::Observation& obs, sim::PlannerOutput& out);
  void Share(const sim::Observation& obs, std::vector<sim::Message>& outbox);
  [[nodiscard]] std::vector<Vec3> MappingRoute(const sim::Observation& obs) const;
  void StartTour(const sim::Observation& obs);
  // Other drones heard within in_sight_timeout_s, in roster order (GCS excluded).
  [[nodiscard]] std::vector<std::pair<std::string, Vec3>> InSight(const sim::Observation& obs) const;
  // The velocity toward the next lattice cell on the way to `goal`; none when the goal cannot be reached.
  // On overlay_ (this tick's). Below the lowest layer: the take-off, straight up (our addition to
  // cyclops.md, see the README).
  [[nodiscard]] std::optional<sim::Setpoint> Step(const sim::Observation& obs, int goal, double speed_mps);
  // Ours (cyclops_escape.cpp): on the ground or in a cell the overlay blocks, near the spawn: the way on
  // the escape map to the nearest open cell at the lowest layer's height. A hold while on the ground
  // and no way is known (or a neighbour climbs); none otherwise (the lattice steps on).
  [[nodiscard]] std::optional<sim::Setpoint> Escape(const sim::Observation& obs, double speed_mps);
  [[nodiscard]] bool TakeoffWait(const sim::Observation& obs, double first_layer_z_m);
  // The straight climb from `p` to `top_z_m` is known blocked: its lattice cell blocked, an escape-map
  // point beside the column, or a drone in sight above it.
  [[nodiscard]] bool ColumnBlocked(const Vec3& p, double top_z_m) const;
  // An escape-map voxel the path may cross: seen free (or unknown in a lattice cell known free), and
  // not beside a drone in sight.
  [[nodiscard]] bool Passable(int voxel) const;
  void Aim(const sim::Observation& obs, sim::PlannerOutput& out) const;
  [[nodiscard]] sim::PlannerOutput Hold(const sim::Observation& obs);
  // The nearer of the start and the GCS (cyclops.md, section 4).
  [[nodiscard]] Vec3 HomePoint(const sim::Observation& obs) const;
  // The time the way home may take (ours, home_way_factor): 0 once going home.
  double HomeWay_s(const sim::Observation& obs);

  CyclopsConfig config_;
  std::string name_;
  sim::NodeRole role_;
  Phase phase_ = Phase::kWaitLattice;
  std::optional<LatticeDef> lattice_;
  std::vector<std::uint8_t> blocked_;
  std::vector<std::uint32_t> blocked_cells_;  // the same, as a list (what is sent)
  std::vector<std::uint8_t> seen_;            // unseen_blocks: cells a lidar ray crossed
  std::vector<std::uint32_t> seen_cells_;     // the same, as a list
  std::vector<std::pair<LatticeDef, std::vector<std::uint32_t>>> early_lists_;  // heard before the lattice
  std::vector<std::pair<LatticeDef, std::vector<std::uint32_t>>> early_seen_;
  std::unordered_set<std::int64_t> occupied_;  // coarse occupancy voxels (explorers)
  int changes_since_sent_ = 0;
  std::map<std::string, Peer> peers_;
  std::optional<Vec3> gcs_m_;
  std::optional<Vec3> start_m_;
  int vehicle_index_ = 0;  // among the roster's vehicles
  std::optional<double> takeoff_since_s_;
  bool escaping_ = false;  // on the escape map's way out, until in an open cell at the lowest layer
  EscapeMap escape_;
  std::vector<Vec3> silent_;  // scratch: a scan's silent rays
  std::optional<double> stuck_since_s_;  // since when no lattice step toward anything was found
  std::optional<int> relaxed_from_;  // stuck there: the overlay is relaxed (BuildOverlay)
  bool tour_moved_ = false;  // a step of this tour was found
  double next_home_path_s_ = 0.0;  // HomeWay_s: when the way home is searched again
  double home_path_m_ = 0.0;       // its length then (0: none found)
  double next_escape_send_s_ = 0.0;
  std::optional<double> wait_map_since_s_;
  std::vector<Vec3> route_;
  std::size_t route_index_ = 0;
  std::vector<Viewpoint> viewpoints_;  // this tour's, all drones'
  std::vector<std::size_t> tour_;      // this drone's share, in flying order
  std::size_t tour_index_ = 0;
  int tours_done_ = 0;
  double next_position_s_ = 0.0;
  double next_broadcast_s_ = 0.0;
  double next_retry_s_ = 0.0;
  std::optional<Vec3> hold_m_;
  bool at_home_ = false;  // reached the home cell: holds where it entered the arrival radius, to the end
  std::string status_;
  std::vector<std::pair<std::string, Vec3>> in_sight_;  // this tick's InSight()
  std::vector<std::uint8_t> overlay_;                   // this tick's Overlay() of blocked_ and in_sight_
};

}  // namespace si::cyclops
