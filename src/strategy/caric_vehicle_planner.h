#pragma once
// The `caric` UAV planners (seed-strategy.md sections 3-7): one class for both roles, since the
// photographer does what the explorer does inside a region, only with a map it receives instead of
// one it senses.
//  - Explorer: maps with its lidar (global map + one submap per box of its team), shares the occupied
//    voxels with its followers, transfers to each box's entry voxel, maps the bottom layer of every
//    photographer region and commands that photographer, inspects its own (last) region one layer in
//    every `layer_stride`, waits for the team, moves on; returns home after the last box.
//  - Photographer: follows its explorer, waits in the entry column, inspects its region when
//    commanded, reports done, waits, follows on, returns home.
// Both broadcast MotionIntent and PositionReport at 10 Hz and plan around the others' voxels.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "map/map_update.h"
#include "search/grid.h"
#include "search/separation.h"
#include "sim/planner.h"
#include "strategy/caric_messages.h"
#include "strategy/task_area.h"
#include "strategy/caric_config.h"

namespace si::strategy {

// Camera angles (angle mode) that point the camera from `from_W` at `target_W`, given the body yaw:
// gimbal yaw relative to the body (clamped to the yaw limit), pitch positive down (clamped), and the
// world yaw the camera should have.
struct GimbalAim {
  double world_yaw_rad = 0.0;
  double gimbal_yaw_rad = 0.0;
  double pitch_rad = 0.0;
};
GimbalAim AimAt(const Vec3& from_W, const Vec3& target_W, double body_yaw_rad, const CaricConfig& config);
// True when the gimbal state points within the tolerance of `aim`.
bool AimReached(const GimbalAim& aim, double body_yaw_rad, const sim::GimbalState& gimbal, const CaricConfig& config);

class CaricVehiclePlanner final : public sim::Planner {
 public:
  enum class Phase {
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

  CaricVehiclePlanner(const CaricConfig& config, std::string name, sim::NodeRole role);
  sim::PlannerOutput Tick(const sim::Observation& observation) override;

  [[nodiscard]] Phase phase() const { return phase_; }
  [[nodiscard]] std::size_t box() const { return box_; }
  [[nodiscard]] const map::MapSet* maps() const { return maps_.get(); }

 private:
  struct Other {
    Vec3 position_m = Vec3::Zero();
    Vec3 velocity_mps = Vec3::Zero();
    Vec3 current_m = Vec3::Zero();
    Vec3 next_m = Vec3::Zero();
    double heard_s = -1e9;
    bool has_intent = false;
  };
  struct LayerTask {
    std::uint16_t map_id = 1;
    std::vector<int> layers;
    std::size_t layer_index = 0;
    bool aim = true;                   // aim the camera at each visited voxel's occupied neighbours
    bool boundary_when_empty = false;  // fly the layer's boundary while it has no occupied voxel
    int enter_attempts = 0;
  };

  [[nodiscard]] bool IsExplorer() const { return role_ == sim::NodeRole::kExplorer; }
  // The phase, the box and the goal of the path, for the replay ("inspect box 2/3 to (75, 50, 31)").
  [[nodiscard]] std::string Status() const;
  void HandleMessage(const sim::Message& m, const sim::Observation& obs, sim::PlannerOutput& out);
  void OnAssignment(const TaskAssignment& assignment, const sim::Observation& obs);
  void Decide(const sim::Observation& obs, sim::PlannerOutput& out);
  void MoveAndAim(const sim::Observation& obs, sim::PlannerOutput& out);
  // config_.separation_m > 0: search::SeparationKeeper over the others' position reports, ranked by
  // role and name (search/priority.h).
  void KeepSeparation(sim::PlannerOutput& out);

  // Plans from the current position to `target_W` (submap `map_id` when both ends are inside it, else
  // the global map). Returns false when no path was found; the current path is then left empty.
  bool PlanTo(const Vec3& target_W, std::uint16_t map_id, int max_expansions, const std::vector<std::string>& ignore);
  void SetPath(const map::VoxelMap& m, const std::vector<map::VoxelIndex>& voxels);
  [[nodiscard]] bool PathDone() const { return path_.empty(); }
  [[nodiscard]] std::vector<map::VoxelIndex> Obstacles(const map::VoxelMap& m,
                                                       const std::vector<std::string>& ignore = {}) const;
  [[nodiscard]] std::vector<Vec3> OtherPositions() const;
  // True when this vehicle may only fly through seen-free voxels of `m` (with fly_seen_free_only: a
  // follower, or a blind explorer, in a submap).
  [[nodiscard]] bool RequiresSeen(const map::VoxelMap& m) const;
  // An explorer whose lidar has been silent for lidar_silent_after_s (with fly_seen_free_only).
  [[nodiscard]] bool Blind() const;
  // Free, and seen if RequiresSeen(m).
  [[nodiscard]] bool Passable(const map::VoxelMap& m, const map::VoxelIndex& v) const;
  // The search view of `m`: occupied voxels are blocked, and unseen ones too if RequiresSeen(m).
  [[nodiscard]] search::GridView View(const map::VoxelMap& m) const;

  // One step of a layer task when idle; false when the task is finished.
  bool StepLayerTask(LayerTask& task, const sim::Observation& obs);
  void StartAiming(const map::VoxelMap& m, const map::VoxelIndex& v, double time_s);

  void StartTransfer(std::size_t box, const sim::Observation& obs);
  void StartRegionWork(const sim::Observation& obs);
  // The layer regions of the current team in submap `map_id` (photographers first, the explorer last).
  [[nodiscard]] std::vector<map::LayerRange> TeamRegions(std::uint16_t map_id) const;
  // kInspect over `region` of submap `map_id`, one layer in every stride, aiming at each visited voxel.
  void StartInspecting(std::uint16_t map_id, const map::LayerRange& region);
  void StartReturnHome();
  void Command(const std::string& member, msg::TeamCommand command);
  void RetryDelivery(const std::string& member);
  [[nodiscard]] map::VoxelIndex EntryColumnTarget(std::uint16_t map_id, const Vec3& position) const;
  [[nodiscard]] const Other* Leader() const;
  // True when `name` has not been heard since max(its last message, since_s, the assignment) for longer
  // than timeout_s.
  [[nodiscard]] bool SilentSince(const std::string& name, double since_s, double timeout_s) const;

  CaricConfig config_;
  std::string name_;
  sim::NodeRole role_;
  double now_s_ = 0.0;
  Vec3 position_m_ = Vec3::Zero();
  double yaw_rad_ = 0.0;
  bool started_ = false;
  Vec3 start_m_ = Vec3::Zero();
  Vec3 hold_m_ = Vec3::Zero();
  double hold_yaw_rad_ = 0.0;

  Phase phase_ = Phase::kWaitAssignment;
  std::optional<TaskArea> team_;
  std::size_t member_index_ = 0;  // photographer: its index in team.members (its region)
  std::unique_ptr<map::MapSet> maps_;
  map::MapShareTracker share_;
  std::uint32_t map_acknowledged_ = 0;  // follower: log entries applied
  double last_share_s_ = -1e9;
  double last_scan_s_ = 0.0;  // explorer: when a lidar scan last arrived
  std::map<std::string, Other> others_;
  search::SeparationKeeper separation_;
  std::optional<Vec3> separation_hold_m_;  // where a hold for separation began
  std::map<std::string, sim::NodeRole> roles_;  // from the observation's roster
  std::vector<std::string> roster_;             // names in roster order
  std::map<std::string, Vec3> starts_;          // others' start positions, from their RosterReports

  std::size_t box_ = 0;
  std::size_t region_ = 0;  // explorer: the photographer region being explored / delivered
  Vec3 entry_m_ = Vec3::Zero();
  bool has_entry_ = false;
  LayerTask task_;
  double phase_since_s_ = 0.0;
  double last_done_sent_s_ = -1e9;
  std::map<std::string, std::int64_t> done_;         // explorer: photographer -> box it reported done
  std::map<std::string, msg::TeamCommand> pending_;  // explorer: commands not acknowledged yet
  std::vector<std::string> acked_;
  int deliver_attempts_ = 0;
  bool moving_on_ = false;  // explorer in kWaitTeam: the next-box / home command is out, not yet heard
  double assigned_s_ = 0.0;
  double wait_began_s_ = 0.0;                                 // when the current wait for the team began (kWaitTeam)
  std::set<std::string> lost_;                                // teammates not heard for too long
  std::vector<map::LayerRange> takeover_;                     // explorer: lost photographers' regions to inspect
  std::set<std::pair<std::string, std::size_t>> taken_over_;  // (photographer, box) regions taken over

  // Motion.
  std::vector<Vec3> path_;  // world points still to fly, the last one the goal
  std::vector<map::VoxelIndex> path_voxels_;
  std::uint16_t path_map_ = 0;
  bool mark_path_visited_ = false;
  double last_plan_s_ = -1e9;
  bool blocked_ = false;
  Vec3 home_m_ = Vec3::Zero();
  int home_attempts_ = 0;
  double last_intent_s_ = -1e9;

  // Aiming.
  std::vector<Vec3> aim_targets_;
  std::size_t aim_index_ = 0;
  double aim_start_s_ = 0.0;
  Vec3 aim_position_m_ = Vec3::Zero();
};

}  // namespace si::strategy
