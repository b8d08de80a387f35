#pragma once
// Every parameter of `cyclops` (shared/docs/peers/cyclops.md), with the values that document gives as
// defaults. A `--strategy-config` YAML file may set any of them by its field name (e.g. grid_m: 5 for
// hangar, as the original did by hand).

#include <filesystem>
#include <string>

#include "core/error.h"

namespace si::cyclops {

struct CyclopsConfig {
  // The world lattice (section 1).
  double grid_m = 6.0;             // cell edge
  double world_margin_m = 5.0;     // the world box: boxes' corners and spawns, grown by this
  double floor_z_m = 2.0;          // the lattice's floor
  double occupancy_voxel_m = 4.0;  // the coarse occupancy map whose voxel centres block cells
  bool block_point_cells = true;   // ours: a lidar point also blocks its own cell (false: cyclops.md)
  // Ours: a cell no explorer's lidar ray has crossed is not flown through (cyclops.md flies unknown
  // space as free: photographers touring on an early list flew into parts not seen yet).
  bool unseen_blocks = true;
  // Ours: a lidar ray that returned nothing (sim::Lidar::SilentRays) makes the cells and escape voxels
  // it crosses seen free, every silent_ray_azimuth_stride-th azimuth of a scan.
  bool silent_rays_free = true;
  int silent_ray_azimuth_stride = 2;
  double min_point_z_m = 2.0;    // lidar points below are ignored
  double overlay_min_z_m = 1.0;  // drones below this (on the ground) do not block cells
  // Phases (section 2).
  double gcs_period_s = 1.0;     // lattice definition and relayed blocked list
  double lattice_wait_s = 5.0;   // without the GCS's lattice by then: one of its own
  double route_shrink_m = 10.0;  // the mapping route's box: the world box shrunk on the sides
  double mapping_speed_mps = 4.0;
  double broadcast_period_s = 1.0;  // an explorer's blocked list while mapping
  int merged_change_voxels = 20;    // after the merge: sent again when more voxels changed
  double explorer_tour_speed_mps = 3.5;
  double photographer_tour_speed_mps = 3.0;
  double speed_step_mps = 1.0;            // lowered after each of the first tours ...
  double explorer_speed_floor_mps = 2.5;  // ... down to these
  double photographer_speed_floor_mps = 2.0;
  // Motion, camera, end (section 4).
  double velocity_gain = 1.0;       // velocity = gain x (next cell centre - position), clamped per axis
  double arrival_radius_m = 1.0;    // a viewpoint or route point counts as reached within this
  double position_period_s = 0.2;   // own position broadcast: who is in sight, for the overlay
  double in_sight_timeout_s = 1.0;  // a drone not heard for longer is out of sight
  double home_before_end_s = 10.0;  // then: toward the nearer of the start and the GCS
  double retry_period_s = 5.0;      // an empty tour is computed again after this
  // Ours: stuck (no lattice step toward anything) this long, a drone counts only the own cells of the
  // later drones in sight, not their neighbours, until two cells from each (the earliest goes first).
  double stuck_yield_s = 3.0;
  // Ours: the way home (the cells' L1 distance at tour speed, times this for detours) is added to
  // home_before_end_s, so that every drone is there, holding, at the end. 0: cyclops.md's fixed time.
  double home_way_factor = 1.5;
  // Take-off (ours; cyclops.md has none): straight up to the lowest layer, one after the other.
  double takeoff_stagger_s = 0.5;    // the i-th vehicle of the roster waits i x this
  double takeoff_clearance_m = 3.0;  // and while a drone this near (horizontally) is climbing
  double takeoff_wait_max_s = 10.0;  // but no longer than this (a neighbour may hover there for good)
  // Leaving the spawn (ours, escape_map.h): a fine voxel map around it, searched for the nearest open
  // lattice cell through space seen free, clear of points and of the drones in sight.
  double escape_voxel_m = 1.0;
  double escape_half_width_m = 20.0;  // the map's box around the spawn
  double escape_height_m = 16.0;      // from the spawn up
  double escape_speed_mps = 1.5;
  int escape_lookahead_voxels = 2;         // the point steered to, along the path
  double escape_ground_margin_m = 0.3;     // lidar points below the spawn's height plus this are the ground
  double separation_m = 1.5;               // horizontal radius around a drone in sight that the path avoids
  double escape_map_period_s = 2.0;        // explorers broadcast their map this often ...
  double escape_map_send_until_s = 120.0;  // ... until this time
  double map_wait_s = 30.0;                // photographers: without a blocked list by then, tour on what they know

  [[nodiscard]] Status Validate() const;
};

Expected<CyclopsConfig> LoadCyclopsConfig(const std::filesystem::path& path);
Expected<CyclopsConfig> ParseCyclopsConfig(const std::string& yaml_text, const std::string& file_name);

}  // namespace si::cyclops
