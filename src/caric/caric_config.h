#pragma once
// The parameters of the seed strategy `caric` (docs/caric-rules.md §16.1-§16.7). Defaults are the
// paper's values; Reference() is what the authors' reference implementation does. Every place where
// the two disagree is a named field, so that both can be measured.

#include <filesystem>
#include <string>

#include "caric/task_area.h"
#include "core/error.h"
#include "map/voxel_map.h"
#include "search/astar.h"
#include "search/layer_search.h"
#include "search/spiral.h"

namespace si::caric {

// Who yields between vehicles (§16.7).
enum class YieldRule {
  kPriority,  // paper: role then name order (search/priority.h); the one without priority waits
  kBlockAll,  // reference: every vehicle treats every other one as an obstacle and waits when blocked
};

template <class SearchConfig>
SearchConfig NoCornerCutting(SearchConfig config) {
  config.allow_corner_cutting = false;
  return config;
}

// How a box's layers are divided among the team (§16.5).
enum class RegionSplit {
  kEqual,       // the reference: interval = floor(layers / M) (with explorer_region_weight)
  kStartDelay,  // map::SplitLayersByStartDelay: fewer stride layers for members that start later
};

struct CaricConfig {
  // --- Maps (§16.3) ---
  // 2.5 m voxels, the ±200/±200/±100 m global map, ±2.5 m drone filter, the paper's insertion rule
  // (`map.hit_margin_m` 0: a point marks its own voxel only). A margin was tried against the cranes
  // collisions: 0.25 m cost 40% of the towers 1E1P score, and forbidding corner cutting fixed them.
  map::VoxelMapConfig map;

  // --- Roster and assignment (§16.1-§16.2) ---
  double roster_timeout_s = 10.0;                 // no new vehicle for this long: the roster is complete
  bool roster_complete_when_all_reported = true;  // paper: a known roster; reference: timeout only
  TaskAreaConfig task_area;                       // path start (paper: GCS, reference: first explorer)
  double assignment_repeat_period_s = 0.5;        // the GCS repeats the assignment until everyone acknowledged

  // --- Searches (§16.4-§16.6) ---
  // Paper: Euclidean step costs; reference 10/14/17, 10 x Manhattan. Neither says whether a diagonal
  // step may pass between occupied voxels; here it may not (both presets), as that is how vehicles
  // clipped structure edges in the first cranes runs.
  search::AStarConfig astar = NoCornerCutting(search::AStarConfig{});
  int transfer_max_expansions = 20000;     // reference 1000
  int return_home_max_expansions = 50000;  // both
  // Flights on the global map first look for a path a voxel clear of the structure with this share of
  // the expansion budget, then for any path (not in the paper or the reference: a bound on replan cost).
  double clearance_search_share = 0.25;
  // Paper: 8-connected Euclidean; reference: unit BFS. No corner cutting (both presets), as for A*.
  search::LayerSearchConfig layer_search = NoCornerCutting(search::LayerSearchConfig{});
  search::EntryOrderConfig entry_order;  // paper: from the nearest voxel, all rings; reference: corner, 3
  int entry_max_layers = 4;              // layers of the submap tried for an entry voxel

  // --- Inspection (§16.5) ---
  // With region_split kEqual: the explorer's (last) region is this many times as deep as a
  // photographer's (paper and reference: 1, equal regions); kStartDelay ignores it. The explorer also
  // flies the bottom layer of every other region first, so with equal regions it finishes last.
  double explorer_region_weight = 1.0;
  // The paper says only "M regions"; the reference splits the layers equally. Equal regions leave the
  // members that start later (photographer k waits for the explorer to map k + 1 bottom layers, the
  // explorer for all of them) the last to finish while the others wait, so that a second photographer
  // added nothing on towers (1E2P scored below 1E1P). `caric`: kStartDelay; `caric-reference`: kEqual.
  RegionSplit region_split = RegionSplit::kStartDelay;
  // Photographers fly, inside a box, only through voxels the explorer's lidar has seen free (its rays
  // crossed them; shared with the occupied voxels) and inspect only from those; so does an explorer
  // whose lidar has been silent for lidar_silent_after_s, which also plans no new flight on the global
  // map (where nothing is marked seen) except home. Not in the paper or the reference, whose maps know
  // only occupied voxels: there a photographer can fly into structure the lidar never saw (it did on
  // towers, 1E2P and 2E3P). On in both presets; false is the paper's behaviour.
  bool fly_seen_free_only = true;
  double lidar_silent_after_s = 1.0;      // no scan for this long: the explorer flies blind (10 Hz lidar)
  int layer_stride = 3;                   // one layer in every `layer_stride` (reference 4)
  double gimbal_aim_tolerance_rad = 0.3;  // an aim is done within this of the target angles
  double gimbal_visit_timeout_s = 3.0;    // a voxel is visited after this long at most
  double gimbal_pitch_limit_rad = 80.0 * kPi / 180.0;
  double gimbal_yaw_limit_rad = kPi / 2.0;

  // --- Motion (§16.5) ---
  double cruise_speed_mps = 2.0;
  double velocity_mode_beyond_m = 2.0;  // position setpoint when nearer than this to the waypoint
  double replan_period_s = 0.5;         // 2 Hz
  double intent_period_s = 0.1;         // MotionIntent broadcast, 10 Hz
  int follow_distance_voxels = 3;       // photographers trail their explorer by this much in transfer

  // --- Commands (§16.5, communication handling) ---
  double command_retry_period_s = 3.0;  // an undelivered command: move (column, then neighbours) this often
  double command_give_up_s = 120.0;     // then go on with the next region; the command stays pending

  // --- Lost teammates (not in the paper: issue 7) ---
  // A teammate not heard for this long is taken to be lost (dead, or out of sight for good). Line of
  // sight inside a box comes and goes, so this is well above the usual silences.
  double teammate_lost_after_s = 120.0;
  // A photographer gives up on its explorer after this long: an explorer inspecting its own region
  // can be out of sight of the waiting column for several minutes.
  double leader_lost_after_s = 300.0;

  // --- Collision avoidance (§16.7) ---
  YieldRule yield_rule = YieldRule::kPriority;
  // Ours, on top of §16.7's voxel rules (which let two vehicles crossing diagonally meet: random
  // structures lost 14 vehicles to each other with the priority rule): within this distance of a
  // higher-ranked vehicle (role, then name) back away, search/separation.h. 0: off (the reference).
  // 2.5 m (one voxel) lost two explorers to each other on random:19.
  double separation_m = 3.0;
  // A hold for separation that lasts this long drops the path it held on (not in the paper: issue 25).
  double separation_hold_max_s = 20.0;

  // --- Take-off, late vehicles, progress (not in the paper or the reference: issue 25; both presets) ---
  // A vehicle lifts only when no higher-ranked vehicle on the ground and no airborne vehicle below its
  // climb height is within this horizontal distance of its spawn (two 0.63 m bodies touch at 1.26 m).
  double takeoff_clearance_m = 2.0;
  double takeoff_wait_max_s = 60.0;     // then it lifts unless an airborne vehicle is low in its column
  double takeoff_climb_max_s = 20.0;    // the climb ends after this even short of its height
  double takeoff_listen_s = 1.0;        // nothing lifts before it listened this long for its neighbours
  double takeoff_vertical_gap_m = 1.0;  // after the wait: the climb stops this far below a body above
  // A transfer that got no 1 m closer to its goal for this long re-plans from scratch (a new entry).
  double transfer_stall_s = 30.0;
  double relay_period_s = 1.0;  // late vehicles' reports to the GCS, the assignment to those without it
  // An explorer the assignment does not name waits this long for a revision that does, then flies home.
  double assignment_wait_max_s = 60.0;

  // --- Return home (§16.6) ---
  double home_height_m = 3.0;          // start + this
  double explorer_home_raise_m = 2.0;  // raise the home target by this when A* fails
  double photographer_home_raise_m = 1.0;
  double return_home_margin_s = 60.0;  // leave for home when the remaining time gets this close

  static CaricConfig Reference();
  [[nodiscard]] Status Validate() const;
};

// Reads a config YAML strictly (unknown keys are errors). A top-level `preset: paper|reference` picks
// the base values; every other key overrides one field, named as in the struct; `map:` and `astar:`
// are nested mappings of their structs' fields; enums are strings (e.g. `yield_rule: block_all`,
// `path_start: first_explorer`, `layer_metric: unit_face4`, `entry_origin: min_corner`). The result is
// validated.
Expected<CaricConfig> LoadCaricConfig(const std::filesystem::path& path);
Expected<CaricConfig> ParseCaricConfig(const std::string& yaml_text, const std::string& file_name);

}  // namespace si::caric
