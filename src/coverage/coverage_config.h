#pragma once
// Every parameter of the `coverage` strategy, with units in the names, and its strict YAML file
// (`--strategy-config`). Distances that depend on the inspection's desired resolution are shares of the
// depth at which a frontal view gets exactly r_des: d_1 = r_des / 0.2719 m per mm/px
// (docs/caric-rules.md §8.7: 7.36 m at 2 mm/px).

#include <filesystem>
#include <string>

#include "core/error.h"
#include "search/astar.h"

namespace si::coverage {

struct CoverageConfig {
  // --- The map every vehicle keeps (explorers build it, the others receive it) ---
  double voxel_size_m = 1.0;
  double map_margin_m = 60.0;      // the map: the boxes' bounding box grown by this horizontally
  double map_top_margin_m = 25.0;  // ... and by this above
  // Within this distance of a box, space nobody has seen free is blocked; farther out it is free unless
  // mapped occupied (the structure lies in the boxes).
  double box_margin_m = 4.0;
  int clearance_voxels = 2;  // paths keep this many voxels (Chebyshev) from occupied ones
  int unknown_clearance_voxels = 1;  // ... and, near a box, this many from voxels nobody has seen
  // Far from the boxes, a vehicle flies down only into voxels seen free (across and up through unseen
  // ones too): roofs and clutter out there lie under it, unmapped (false: unseen counts as free).
  bool far_descent_seen_only = true;
  // ... unless this many searches for the same goal found no such way (0: never): then it may descend
  // through unseen space as before (a way home that must come down from high above unseen ground).
  int far_descent_failed_plans = 3;
  // ... and below this height it flies into unseen space only upward (clutter stands low; 0: no floor).
  double far_unseen_floor_m = 7.0;
  // A photographer (no lidar) flies only through space seen free, far from the boxes too: structure
  // outside the boxes (sheds, machines, fences) is mapped only where an explorer's lidar saw it. Off:
  // measured on random:1..30 it took the collisions from 5 to 1, but cost cranes and crane a fifth of
  // their score (docs/coverage.md, session 14).
  bool photographers_seen_only = false;
  int carve_ray_stride = 2;  // every n-th lidar return carves its free space
  double min_altitude_m = 2.0;

  // --- Mapping from outside (explorers) ---
  double orbit_distance_m = 12.0;  // the route runs this far outside each box's footprint
  double orbit_layer_spacing_m = 25.0;
  double mapping_speed_mps = 6.0;
  double mapping_time_share = 0.35;  // mapping ends at this share of the time limit at the latest
  // An explorer with teammates plans a first set of views for them after this many loops of its route
  // (0: only once mapping is done), hands them out and maps on; the final plan covers what is left.
  int early_plan_after_loops = 3;
  double early_plan_time_share = 0.08;  // ... or at this share of the time limit, whichever comes first
  // After the first plan, while it maps: a new plan for the teammates in sight this often (0: none).
  double plan_period_s = 60.0;
  // Each plan shares the views not yet done again, with the new ones (false: it appends the new views
  // to what each one holds).
  bool replan_tours = true;
  // Out of views with time left, an explorer takes its lidar to the map's frontiers near the boxes
  // (frontier_probe.h), planning views of what it finds, until none within reach is worth it or it is
  // time to go home (false: it goes home).
  bool probe_frontiers = true;
  int probe_search_voxels = 60000;      // the frontier search visits at most this many flyable voxels
  int probe_min_gain_voxels = 8;        // a frontier must show this many unseen voxels near a box
  double probe_visited_radius_m = 4.0;  // frontiers this close to an earlier probe are skipped

  // --- Views ---
  double standoff_share = 0.85;       // the view distance, a share of d_1
  double max_view_depth_share = 1.2;  // a surface voxel counts as seen up to this share of d_1
  double min_view_depth_m = 1.5;
  double max_incidence_deg = 65.0;  // between the view ray and the surface normal
  double fov_margin_deg = 6.0;      // inside the 80 x 60 deg field of view by this much
  int candidate_stride_voxels = 2;  // one candidate view per this many surface voxels along each axis
  // Where no stand-off along the normal is flyable, views from directions tilted off it by half this
  // and this (0: along the normal only); below max_incidence_deg. Off: at 55 it raised cranes and the
  // random structures but slowed towers (1394 at 300 s, under its 1487.5 bar) and cost hangar 13%
  // (docs/coverage.md, session 14).
  double view_tilt_max_deg = 0.0;
  int min_new_coverage = 3;         // a view must see this many not yet covered surface voxels
  // ... and this share of its footprint at the stand-off to be planned at once; views below it wait in
  // a reserve that plans draw on while the team has time to spare.
  double main_view_share = 0.1;

  // --- Flying ---
  double transit_speed_mps = 4.5;
  double braking_mps2 = 2.5;  // the speed along a path is what allows stopping at its end at this rate
  double dwell_s = 0.1;          // held at a view, aimed, before going on (one capture period)
  // A view counts as reached below this speed, and below 90% of the blur-free speed at the stand-off.
  double settle_speed_mps = 1.0;
  double aim_tolerance_rad = 0.06;
  // Head home when the way there would leave less than home_margin_s + home_margin_share x the time
  // limit to spare.
  double home_margin_s = 8.0;
  double home_margin_share = 0.02;
  // Upload visits: a vehicle touring that has not heard the GCS (so not uploaded) for this long flies
  // to the nearest place it has heard the GCS from, if that is within upload_visit_max_m, then goes on
  // (0: never).
  double upload_period_s = 150.0;
  double upload_visit_max_m = 80.0;
  // A photographer without views yet follows its explorer at this distance (0: waits on the ground),
  // so that it hears the map as it grows and is at hand when its first views come.
  double follow_distance_m = 8.0;
  // An explorer takes over the views a teammate has not done when it has not heard it for this long
  // while the teammate was touring (its own views first).
  double teammate_lost_after_s = 90.0;
  double separation_m = 6.0;    // a vehicle that comes this close to a higher-priority one holds
  double replan_period_s = 1.0;
  double give_up_stop_s = 25.0;  // a view not reached in this long is dropped
  double tour_repeat_period_s = 1.0;
  double rendezvous_timeout_s = 60.0;  // an explorer looks this long for teammates without their tour

  // --- Take-off (coverage_takeoff.h) and the bounds on every wait ---
  double takeoff_listen_s = 0.6;        // on the ground this long first: the neighbours' beacons come in
  double takeoff_clearance_m = 2.5;     // a climb column's radius kept clear (bodies touch at 1.26 m)
  double takeoff_vertical_gap_m = 2.0;  // kept between a climbing body and one above it
  // After this long on the ground only the vehicles it would touch on the way up count, and it climbs
  // slowly (takeoff_slow_climb_mps) through space nobody has seen, if none is known occupied.
  double takeoff_wait_max_s = 20.0;
  double takeoff_slow_climb_mps = 0.5;
  double takeoff_climb_max_s = 40.0;  // the climb ends here (wherever it got to)
  // A photographer that has not had its explorer's map this long after the start takes off on its own
  // and flies toward its team's boxes (where its explorer maps, so in its sight).
  double wait_max_s = 60.0;
  // Following an explorer silent three times this long (not joined to another one as lost): home.
  double follow_silent_max_s = 30.0;
  double home_max_s = 120.0;  // a way home not flown in this long ends where the vehicle is (idle)
  double home_stall_s = 10.0;  // ... and so does one that came no nearer (by 1 m) in this long
  search::AStarConfig astar = [] {
    search::AStarConfig a;
    a.max_expansions = 30000;
    a.allow_corner_cutting = false;
    return a;
  }();

  [[nodiscard]] Status Validate() const;
};

Expected<CoverageConfig> LoadCoverageConfig(const std::filesystem::path& path);
Expected<CoverageConfig> ParseCoverageConfig(const std::string& yaml_text, const std::string& file_name);

}  // namespace si::coverage
