#pragma once
// The state a `caric` UAV planner keeps, shared by its rooms (caric_vehicle_planner.h lists them): who it
// is, what it has heard, its team and maps, where the mission stands, its team ledger and its motion.
// Plain data with the queries every room asks; the rooms are free functions over it.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "caric/caric_config.h"
#include "caric/caric_messages.h"
#include "caric/caric_motion_state.h"
#include "caric/caric_team_ledger.h"
#include "caric/task_area.h"
#include "map/map_update.h"
#include "search/grid.h"
#include "sim/planner.h"

namespace si::caric {

enum class CaricPhase {
  kWaitAssignment,
  kTransfer,        // explorer: to the entry voxel of the box; photographer: following the explorer
  kWaitAtEntry,     // photographer: in the entry column
  kExploreRegion,   // explorer: the bottom layer of a photographer's region
  kDeliverCommand,  // explorer: until the photographer acknowledges kInspectRegion
  kInspect,         // a region, one layer in every stride
  kWaitTeam,        // explorer: for the photographers' done; photographer: for the next command
  kReturnHome,
  kHome,
};

// Another vehicle, as last heard (PositionReport, MotionIntent).
struct HeardVehicle {
  Vec3 position_m = Vec3::Zero();
  Vec3 velocity_mps = Vec3::Zero();
  Vec3 current_m = Vec3::Zero();
  Vec3 next_m = Vec3::Zero();
  double heard_s = -1e9;
  bool has_intent = false;
};

// Layers of a submap to fly one after the other (exploring a region's bottom layer, inspecting).
struct LayerTask {
  std::uint16_t map_id = 1;
  std::vector<int> layers;
  std::size_t layer_index = 0;
  bool aim = true;                   // aim the camera at each visited voxel's occupied neighbours
  bool boundary_when_empty = false;  // fly the layer's boundary while it has no occupied voxel
  int enter_attempts = 0;
};

// Take-off (caric/caric_takeoff.h): on the ground, climbing the spawn column, or done.
enum class TakeoffStage { kGround, kClimb, kDone };
struct TakeoffState {
  TakeoffStage stage = TakeoffStage::kGround;
  double wait_began_s = 0.0;
  double climb_began_s = 0.0;
  Vec3 target_m = Vec3::Zero();
  const char* blocker = nullptr;  // why it still waits on the ground (the replay's status)
};

// Others' intents older than this are ignored.
inline constexpr double kCaricIntentValid_s = 2.0;

struct CaricVehicle {
  CaricVehicle(const CaricConfig& config_in, std::string name_in, sim::NodeRole role_in)
      : config(config_in), name(std::move(name_in)), role(role_in) {}

  // Identity and own state.
  CaricConfig config;
  std::string name;
  sim::NodeRole role;
  double now_s = 0.0;
  Vec3 position_m = Vec3::Zero();
  double yaw_rad = 0.0;
  Vec3 start_m = Vec3::Zero();
  double last_scan_s = 0.0;  // explorer: when a lidar scan last arrived

  // What it has heard.
  std::map<std::string, HeardVehicle> others;
  std::map<std::string, sim::NodeRole> roles;  // from the observation's roster
  std::vector<std::string> roster;             // names in roster order
  std::map<std::string, Vec3> starts;          // others' start positions, from their RosterReports
  std::string gcs_name;                        // from the roster

  // Relaying (caric/caric_relay.h).
  std::optional<TaskAssignment> latest_assignment;         // the newest revision heard
  std::map<std::string, msg::RosterReport> unnamed_heard;  // reports of vehicles it does not name
  double last_relay_s = -1e9;
  double last_assignment_forward_s = -1e9;
  double unnamed_since_s = -1.0;  // when an assignment not naming this vehicle first came (-1: none)

  // Team and maps.
  std::optional<TaskArea> team;
  std::size_t member_index = 0;  // photographer: its index in team.photographers (its region)
  // Explorer: its team's members in a newer revision of the assignment (a photographer heard late),
  // taken on at the next box, since the regions of a box are split among the members it began with.
  std::optional<Team> next_team;
  std::unique_ptr<map::MapSet> maps;
  std::uint32_t map_acknowledged = 0;  // follower: map log entries applied
  double assigned_s = 0.0;

  // Where the mission stands.
  CaricPhase phase = CaricPhase::kWaitAssignment;
  double phase_since_s = 0.0;
  std::size_t box = 0;
  std::size_t region = 0;  // explorer: the photographer region being explored / delivered
  Vec3 entry_m = Vec3::Zero();
  bool has_entry = false;
  LayerTask task;
  double last_done_sent_s = -1e9;  // photographer: when it last reported its region done
  int deliver_attempts = 0;        // explorer: retries of the command being delivered
  bool moving_on = false;          // explorer in kWaitTeam: the next-box / home command is out, not yet heard
  double wait_began_s = 0.0;       // when the current wait for the team began (kWaitTeam)
  Vec3 home_m = Vec3::Zero();
  int home_attempts = 0;
  TakeoffState takeoff;
  // Progress watch in kTransfer: the best distance to the goal so far, and when it last got 1 m better.
  double transfer_best_m = 1e18;
  double transfer_progress_s = 0.0;
  int transfer_stalls = 0;  // times the watch fired in this transfer: then the entry search gets more budget

  TeamLedger ledger;
  CaricMotionState motion;

  [[nodiscard]] bool IsExplorer() const { return role == sim::NodeRole::kExplorer; }
  // The submap of the current box.
  [[nodiscard]] std::uint16_t BoxMap() const { return static_cast<std::uint16_t>(box + 1); }
  // An explorer whose lidar has been silent for lidar_silent_after_s (with fly_seen_free_only).
  [[nodiscard]] bool Blind() const;
  // True when this vehicle may only fly through seen-free voxels of `m` (with fly_seen_free_only: a
  // follower, or a blind explorer, in a submap).
  [[nodiscard]] bool RequiresSeen(const map::VoxelMap& m) const;
  // Free, and seen if RequiresSeen(m).
  [[nodiscard]] bool Passable(const map::VoxelMap& m, const map::VoxelIndex& v) const;
  // The search view of `m`: occupied voxels are blocked, and unseen ones too if RequiresSeen(m).
  [[nodiscard]] search::GridView View(const map::VoxelMap& m) const;
  // The voxels of the others heard within kCaricIntentValid_s (position, and intent if any), except
  // those named in `ignore`.
  [[nodiscard]] std::vector<map::VoxelIndex> Obstacles(const map::VoxelMap& m,
                                                       const std::vector<std::string>& ignore = {}) const;
  // The positions of the others heard in the last 5 s (the lidar ignores returns on them).
  [[nodiscard]] std::vector<Vec3> OtherPositions() const;
  // True when `other` has not been heard since max(its last message, since_s, the assignment) for longer
  // than timeout_s.
  [[nodiscard]] bool SilentSince(const std::string& other, double since_s, double timeout_s) const;
  // The team's explorer as heard, or null.
  [[nodiscard]] const HeardVehicle* Leader() const;
  // Explorer: the photographers it shares its map with (its team's, and those joining at the next box).
  [[nodiscard]] std::vector<std::string> Followers() const;
};

}  // namespace si::caric
