#include "coverage/coverage_config.h"

#include <cmath>

#include "core/strict_yaml.h"

namespace si::coverage {
namespace {

CoverageConfig ParseNode(const YAML::Node& root, const std::string& file) {
  StrictYamlMap m(root, file, "");
  CoverageConfig c;
  c.voxel_size_m = m.Number("voxel_size_m", false, c.voxel_size_m);
  c.map_margin_m = m.Number("map_margin_m", false, c.map_margin_m);
  c.map_top_margin_m = m.Number("map_top_margin_m", false, c.map_top_margin_m);
  c.box_margin_m = m.Number("box_margin_m", false, c.box_margin_m);
  c.clearance_voxels = m.Integer("clearance_voxels", c.clearance_voxels);
  c.unknown_clearance_voxels = m.Integer("unknown_clearance_voxels", c.unknown_clearance_voxels);
  c.far_descent_seen_only = m.Bool("far_descent_seen_only", c.far_descent_seen_only);
  c.photographers_seen_only = m.Bool("photographers_seen_only", c.photographers_seen_only);
  c.far_descent_failed_plans = m.Integer("far_descent_failed_plans", c.far_descent_failed_plans);
  c.far_unseen_floor_m = m.Number("far_unseen_floor_m", false, c.far_unseen_floor_m);
  c.carve_ray_stride = m.Integer("carve_ray_stride", c.carve_ray_stride);
  c.min_altitude_m = m.Number("min_altitude_m", false, c.min_altitude_m);
  c.orbit_distance_m = m.Number("orbit_distance_m", false, c.orbit_distance_m);
  c.orbit_layer_spacing_m = m.Number("orbit_layer_spacing_m", false, c.orbit_layer_spacing_m);
  c.mapping_speed_mps = m.Number("mapping_speed_mps", false, c.mapping_speed_mps);
  c.mapping_time_share = m.Number("mapping_time_share", false, c.mapping_time_share);
  c.early_plan_after_loops = m.Integer("early_plan_after_loops", c.early_plan_after_loops);
  c.early_plan_time_share = m.Number("early_plan_time_share", false, c.early_plan_time_share);
  c.plan_period_s = m.Number("plan_period_s", false, c.plan_period_s);
  c.replan_tours = m.Bool("replan_tours", c.replan_tours);
  c.probe_frontiers = m.Bool("probe_frontiers", c.probe_frontiers);
  c.probe_search_voxels = m.Integer("probe_search_voxels", c.probe_search_voxels);
  c.probe_min_gain_voxels = m.Integer("probe_min_gain_voxels", c.probe_min_gain_voxels);
  c.probe_visited_radius_m = m.Number("probe_visited_radius_m", false, c.probe_visited_radius_m);
  c.standoff_share = m.Number("standoff_share", false, c.standoff_share);
  c.max_view_depth_share = m.Number("max_view_depth_share", false, c.max_view_depth_share);
  c.min_view_depth_m = m.Number("min_view_depth_m", false, c.min_view_depth_m);
  c.max_incidence_deg = m.Number("max_incidence_deg", false, c.max_incidence_deg);
  c.fov_margin_deg = m.Number("fov_margin_deg", false, c.fov_margin_deg);
  c.candidate_stride_voxels = m.Integer("candidate_stride_voxels", c.candidate_stride_voxels);
  c.view_tilt_max_deg = m.Number("view_tilt_max_deg", false, c.view_tilt_max_deg);
  c.min_new_coverage = m.Integer("min_new_coverage", c.min_new_coverage);
  c.main_view_share = m.Number("main_view_share", false, c.main_view_share);
  c.transit_speed_mps = m.Number("transit_speed_mps", false, c.transit_speed_mps);
  c.braking_mps2 = m.Number("braking_mps2", false, c.braking_mps2);
  c.dwell_s = m.Number("dwell_s", false, c.dwell_s);
  c.settle_speed_mps = m.Number("settle_speed_mps", false, c.settle_speed_mps);
  c.aim_tolerance_rad = m.Number("aim_tolerance_rad", false, c.aim_tolerance_rad);
  c.home_margin_s = m.Number("home_margin_s", false, c.home_margin_s);
  c.home_margin_share = m.Number("home_margin_share", false, c.home_margin_share);
  c.upload_period_s = m.Number("upload_period_s", false, c.upload_period_s);
  c.upload_visit_max_m = m.Number("upload_visit_max_m", false, c.upload_visit_max_m);
  c.follow_distance_m = m.Number("follow_distance_m", false, c.follow_distance_m);
  c.teammate_lost_after_s = m.Number("teammate_lost_after_s", false, c.teammate_lost_after_s);
  c.separation_m = m.Number("separation_m", false, c.separation_m);
  c.replan_period_s = m.Number("replan_period_s", false, c.replan_period_s);
  c.give_up_stop_s = m.Number("give_up_stop_s", false, c.give_up_stop_s);
  c.tour_repeat_period_s = m.Number("tour_repeat_period_s", false, c.tour_repeat_period_s);
  c.rendezvous_timeout_s = m.Number("rendezvous_timeout_s", false, c.rendezvous_timeout_s);
  c.takeoff_listen_s = m.Number("takeoff_listen_s", false, c.takeoff_listen_s);
  c.takeoff_clearance_m = m.Number("takeoff_clearance_m", false, c.takeoff_clearance_m);
  c.takeoff_vertical_gap_m = m.Number("takeoff_vertical_gap_m", false, c.takeoff_vertical_gap_m);
  c.takeoff_wait_max_s = m.Number("takeoff_wait_max_s", false, c.takeoff_wait_max_s);
  c.takeoff_slow_climb_mps = m.Number("takeoff_slow_climb_mps", false, c.takeoff_slow_climb_mps);
  c.takeoff_climb_max_s = m.Number("takeoff_climb_max_s", false, c.takeoff_climb_max_s);
  c.wait_max_s = m.Number("wait_max_s", false, c.wait_max_s);
  c.follow_silent_max_s = m.Number("follow_silent_max_s", false, c.follow_silent_max_s);
  c.home_max_s = m.Number("home_max_s", false, c.home_max_s);
  c.home_stall_s = m.Number("home_stall_s", false, c.home_stall_s);
  c.astar.max_expansions = m.Integer("astar_max_expansions", c.astar.max_expansions);
  m.Finish();
  return c;
}

}  // namespace

Status CoverageConfig::Validate() const {
  const auto fail = [](const std::string& what) -> Status { return Error{"coverage config: " + what}; };
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!(voxel_size_m >= 0.25 && voxel_size_m <= 5.0)) return fail("voxel_size_m must be in [0.25, 5]");
  if (!positive(map_margin_m) || !positive(map_top_margin_m)) return fail("map margins must be > 0");
  if (!(box_margin_m >= 0.0 && std::isfinite(box_margin_m))) return fail("box_margin_m must be >= 0");
  if (clearance_voxels < 0 || clearance_voxels > 4) return fail("clearance_voxels must be in [0, 4]");
  if (far_descent_failed_plans < 0) return fail("far_descent_failed_plans must be >= 0");
  if (!(far_unseen_floor_m >= 0.0 && std::isfinite(far_unseen_floor_m))) return fail("far_unseen_floor_m must be >= 0");
  if (unknown_clearance_voxels < 0 || unknown_clearance_voxels > 2)
    return fail("unknown_clearance_voxels must be in [0, 2]");
  if (carve_ray_stride < 1 || carve_ray_stride > 64) return fail("carve_ray_stride must be in [1, 64]");
  if (!(min_altitude_m >= 0.5 && std::isfinite(min_altitude_m))) return fail("min_altitude_m must be >= 0.5");
  if (!positive(orbit_distance_m) || !positive(orbit_layer_spacing_m)) return fail("orbit distances must be > 0");
  if (!positive(mapping_speed_mps) || !positive(transit_speed_mps) || !positive(braking_mps2))
    return fail("speeds must be > 0");
  if (!(mapping_time_share > 0.0 && mapping_time_share < 1.0)) return fail("mapping_time_share must be in (0, 1)");
  if (early_plan_after_loops < 0 || early_plan_after_loops > 100)
    return fail("early_plan_after_loops must be in [0, 100]");
  if (probe_search_voxels < 1 || probe_search_voxels > 10000000)
    return fail("probe_search_voxels must be in [1, 10000000]");
  if (probe_min_gain_voxels < 1 || probe_min_gain_voxels > 343)
    return fail("probe_min_gain_voxels must be in [1, 343] (the 7 x 7 x 7 voxels counted)");
  if (!positive(probe_visited_radius_m)) return fail("probe_visited_radius_m must be > 0");
  if (!(view_tilt_max_deg >= 0.0 && view_tilt_max_deg < max_incidence_deg))
    return fail("view_tilt_max_deg must be in [0, max_incidence_deg)");
  if (!(early_plan_time_share >= 0.0 && early_plan_time_share < 1.0))
    return fail("early_plan_time_share must be in [0, 1)");
  if (!(main_view_share >= 0.0 && main_view_share <= 1.0)) return fail("main_view_share must be in [0, 1]");
  if (!(plan_period_s >= 0.0 && plan_period_s <= 1e5)) return fail("plan_period_s must be in [0, 100000]");
  if (!(standoff_share > 0.1 && standoff_share <= 1.5)) return fail("standoff_share must be in (0.1, 1.5]");
  if (!(max_view_depth_share >= standoff_share && max_view_depth_share <= 2.0))
    return fail("max_view_depth_share must be in [standoff_share, 2]");
  if (!positive(min_view_depth_m)) return fail("min_view_depth_m must be > 0");
  if (!(max_incidence_deg > 0.0 && max_incidence_deg < 90.0)) return fail("max_incidence_deg must be in (0, 90)");
  if (!(fov_margin_deg >= 0.0 && fov_margin_deg < 30.0)) return fail("fov_margin_deg must be in [0, 30)");
  if (candidate_stride_voxels < 1 || candidate_stride_voxels > 16)
    return fail("candidate_stride_voxels must be in [1, 16]");
  if (min_new_coverage < 1) return fail("min_new_coverage must be >= 1");
  if (!(dwell_s >= 0.0 && std::isfinite(dwell_s))) return fail("dwell_s must be >= 0");
  if (!positive(settle_speed_mps) || !positive(aim_tolerance_rad)) return fail("settle and aim tolerances must be > 0");
  if (!(home_margin_s >= 0.0 && std::isfinite(home_margin_s))) return fail("home_margin_s must be >= 0");
  if (!(home_margin_share >= 0.0 && home_margin_share < 0.5)) return fail("home_margin_share must be in [0, 0.5)");
  if (!positive(separation_m)) return fail("separation_m must be > 0");
  if (!positive(teammate_lost_after_s)) return fail("teammate_lost_after_s must be > 0");
  if (!(follow_distance_m == 0.0 || (follow_distance_m >= separation_m && follow_distance_m <= 50.0)))
    return fail("follow_distance_m must be 0 or in [separation_m, 50]");
  if (!(upload_period_s >= 0.0 && std::isfinite(upload_period_s)) ||
      !(upload_visit_max_m >= 0.0 && std::isfinite(upload_visit_max_m)))
    return fail("upload_period_s and upload_visit_max_m must be >= 0");
  if (!positive(replan_period_s) || !positive(give_up_stop_s) || !positive(tour_repeat_period_s) ||
      !positive(rendezvous_timeout_s))
    return fail("periods must be > 0");
  if (!(takeoff_listen_s >= 0.0 && takeoff_listen_s <= 10.0)) return fail("takeoff_listen_s must be in [0, 10]");
  if (!(takeoff_clearance_m >= 1.3 && takeoff_clearance_m <= 20.0))
    return fail("takeoff_clearance_m must be in [1.3, 20] (two bodies touch at 1.26 m)");
  if (!(takeoff_vertical_gap_m >= 1.3 && takeoff_vertical_gap_m <= 20.0))
    return fail("takeoff_vertical_gap_m must be in [1.3, 20]");
  if (!positive(takeoff_wait_max_s) || !positive(takeoff_slow_climb_mps) || !positive(takeoff_climb_max_s) ||
      !positive(wait_max_s) || !positive(follow_silent_max_s) || !positive(home_max_s) || !positive(home_stall_s))
    return fail("take-off, wait, follow and home bounds must be > 0");
  if (const Status a = astar.Validate(); !a) return fail(a.error().message);
  return Ok{};
}

Expected<CoverageConfig> LoadCoverageConfig(const std::filesystem::path& path) {
  return LoadYamlConfig(path.string(), ParseNode);
}

Expected<CoverageConfig> ParseCoverageConfig(const std::string& yaml_text, const std::string& file_name) {
  return ParseYamlConfig(yaml_text, file_name, ParseNode);
}

}  // namespace si::coverage
