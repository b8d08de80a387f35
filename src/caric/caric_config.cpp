#include "caric/caric_config.h"

#include <cmath>
#include <sstream>

#include "core/strict_yaml.h"

namespace si::caric {
namespace {

std::string ReadChoice(StrictYamlMap& m, const std::string& key, const std::string& fallback,
                       std::initializer_list<const char*> choices) {
  const std::string v = m.String(key, false, fallback);
  std::string all;
  for (const char* c : choices) {
    if (v == c) return v;
    all += (all.empty() ? "" : ", ") + std::string(c);
  }
  throw m.Fail(m.Required(key), "key '" + m.Join(key) + "': expected one of " + all + ", got '" + v + "'");
}

CaricConfig ParseNode(const YAML::Node& root, const std::string& file) {
  StrictYamlMap top(root, file, "");
  const std::string preset = ReadChoice(top, "preset", "paper", {"paper", "reference"});
  CaricConfig c = preset == "reference" ? CaricConfig::Reference() : CaricConfig{};

  if (top.Has("map")) {
    StrictYamlMap m(top.Required("map"), file, "map");
    c.map.voxel_size_m = m.Number("voxel_size_m", false, c.map.voxel_size_m);
    c.map.global_min_W_m = m.Vector("global_min_W_m", false, c.map.global_min_W_m);
    c.map.global_max_W_m = m.Vector("global_max_W_m", false, c.map.global_max_W_m);
    c.map.ground_clearance_m = m.Number("ground_clearance_m", false, c.map.ground_clearance_m);
    c.map.drone_filter_half_size_m = m.Number("drone_filter_half_size_m", false, c.map.drone_filter_half_size_m);
    const std::string shape =
        ReadChoice(m, "drone_filter_shape",
                   c.map.drone_filter_shape == map::DroneFilterShape::kCube ? "cube" : "sphere", {"cube", "sphere"});
    c.map.drone_filter_shape = shape == "cube" ? map::DroneFilterShape::kCube : map::DroneFilterShape::kSphere;
    c.map.submap_padding_voxels = m.Integer("submap_padding_voxels", c.map.submap_padding_voxels);
    c.map.hit_margin_m = m.Number("hit_margin_m", false, c.map.hit_margin_m);
    m.Finish();
  }
  c.roster_timeout_s = top.Number("roster_timeout_s", false, c.roster_timeout_s);
  c.roster_complete_when_all_reported =
      top.Bool("roster_complete_when_all_reported", c.roster_complete_when_all_reported);
  {
    const std::string start =
        ReadChoice(top, "path_start", c.task_area.path_start == PathStart::kGcs ? "gcs" : "first_explorer",
                   {"gcs", "first_explorer"});
    c.task_area.path_start = start == "gcs" ? PathStart::kGcs : PathStart::kFirstExplorer;
  }
  c.task_area.split_tolerance_fraction =
      top.Number("split_tolerance_fraction", false, c.task_area.split_tolerance_fraction);
  c.assignment_repeat_period_s = top.Number("assignment_repeat_period_s", false, c.assignment_repeat_period_s);
  if (top.Has("astar")) {
    StrictYamlMap m(top.Required("astar"), file, "astar");
    c.astar.face_step_cost = m.Number("face_step_cost", false, c.astar.face_step_cost);
    c.astar.edge_step_cost = m.Number("edge_step_cost", false, c.astar.edge_step_cost);
    c.astar.corner_step_cost = m.Number("corner_step_cost", false, c.astar.corner_step_cost);
    const std::string h =
        ReadChoice(m, "heuristic", c.astar.heuristic == search::AStarHeuristic::kOctile ? "octile" : "manhattan",
                   {"octile", "manhattan"});
    c.astar.heuristic = h == "octile" ? search::AStarHeuristic::kOctile : search::AStarHeuristic::kManhattan;
    c.astar.max_expansions = m.Integer("max_expansions", c.astar.max_expansions);
    c.astar.allow_corner_cutting = m.Bool("allow_corner_cutting", c.astar.allow_corner_cutting);
    m.Finish();
  }
  c.transfer_max_expansions = top.Integer("transfer_max_expansions", c.transfer_max_expansions);
  c.return_home_max_expansions = top.Integer("return_home_max_expansions", c.return_home_max_expansions);
  c.layer_search.allow_corner_cutting = top.Bool("layer_allow_corner_cutting", c.layer_search.allow_corner_cutting);
  c.explorer_region_weight = top.Number("explorer_region_weight", false, c.explorer_region_weight);
  {
    const std::string split = ReadChoice(
        top, "region_split", c.region_split == RegionSplit::kEqual ? "equal" : "start_delay", {"equal", "start_delay"});
    c.region_split = split == "equal" ? RegionSplit::kEqual : RegionSplit::kStartDelay;
  }
  c.fly_seen_free_only = top.Bool("fly_seen_free_only", c.fly_seen_free_only);
  c.lidar_silent_after_s = top.Number("lidar_silent_after_s", false, c.lidar_silent_after_s);
  c.clearance_search_share = top.Number("clearance_search_share", false, c.clearance_search_share);
  c.command_retry_period_s = top.Number("command_retry_period_s", false, c.command_retry_period_s);
  c.command_give_up_s = top.Number("command_give_up_s", false, c.command_give_up_s);
  c.teammate_lost_after_s = top.Number("teammate_lost_after_s", false, c.teammate_lost_after_s);
  c.leader_lost_after_s = top.Number("leader_lost_after_s", false, c.leader_lost_after_s);
  {
    const std::string metric = ReadChoice(
        top, "layer_metric", c.layer_search.metric == search::LayerMetric::kEuclidean8 ? "euclidean8" : "unit_face4",
        {"euclidean8", "unit_face4"});
    c.layer_search.metric = metric == "euclidean8" ? search::LayerMetric::kEuclidean8 : search::LayerMetric::kUnitFace4;
    const std::string origin =
        ReadChoice(top, "entry_origin",
                   c.entry_order.origin == search::EntryOrigin::kNearestVoxel ? "nearest_voxel" : "min_corner",
                   {"nearest_voxel", "min_corner"});
    c.entry_order.origin =
        origin == "nearest_voxel" ? search::EntryOrigin::kNearestVoxel : search::EntryOrigin::kMinCorner;
  }
  c.entry_order.max_ring = top.Integer("entry_max_ring", c.entry_order.max_ring);
  c.entry_max_layers = top.Integer("entry_max_layers", c.entry_max_layers);
  c.layer_stride = top.Integer("layer_stride", c.layer_stride);
  c.gimbal_aim_tolerance_rad = top.Number("gimbal_aim_tolerance_rad", false, c.gimbal_aim_tolerance_rad);
  c.gimbal_visit_timeout_s = top.Number("gimbal_visit_timeout_s", false, c.gimbal_visit_timeout_s);
  c.gimbal_pitch_limit_rad = top.Number("gimbal_pitch_limit_rad", false, c.gimbal_pitch_limit_rad);
  c.gimbal_yaw_limit_rad = top.Number("gimbal_yaw_limit_rad", false, c.gimbal_yaw_limit_rad);
  c.cruise_speed_mps = top.Number("cruise_speed_mps", false, c.cruise_speed_mps);
  c.velocity_mode_beyond_m = top.Number("velocity_mode_beyond_m", false, c.velocity_mode_beyond_m);
  c.replan_period_s = top.Number("replan_period_s", false, c.replan_period_s);
  c.intent_period_s = top.Number("intent_period_s", false, c.intent_period_s);
  c.follow_distance_voxels = top.Integer("follow_distance_voxels", c.follow_distance_voxels);
  {
    const std::string rule = ReadChoice(
        top, "yield_rule", c.yield_rule == YieldRule::kPriority ? "priority" : "block_all", {"priority", "block_all"});
    c.yield_rule = rule == "priority" ? YieldRule::kPriority : YieldRule::kBlockAll;
  }
  c.separation_m = top.Number("separation_m", false, c.separation_m);
  c.separation_hold_max_s = top.Number("separation_hold_max_s", false, c.separation_hold_max_s);
  c.takeoff_clearance_m = top.Number("takeoff_clearance_m", false, c.takeoff_clearance_m);
  c.takeoff_wait_max_s = top.Number("takeoff_wait_max_s", false, c.takeoff_wait_max_s);
  c.takeoff_climb_max_s = top.Number("takeoff_climb_max_s", false, c.takeoff_climb_max_s);
  c.takeoff_listen_s = top.Number("takeoff_listen_s", false, c.takeoff_listen_s);
  c.takeoff_vertical_gap_m = top.Number("takeoff_vertical_gap_m", false, c.takeoff_vertical_gap_m);
  c.transfer_stall_s = top.Number("transfer_stall_s", false, c.transfer_stall_s);
  c.relay_period_s = top.Number("relay_period_s", false, c.relay_period_s);
  c.assignment_wait_max_s = top.Number("assignment_wait_max_s", false, c.assignment_wait_max_s);
  c.home_height_m = top.Number("home_height_m", false, c.home_height_m);
  c.explorer_home_raise_m = top.Number("explorer_home_raise_m", false, c.explorer_home_raise_m);
  c.photographer_home_raise_m = top.Number("photographer_home_raise_m", false, c.photographer_home_raise_m);
  c.return_home_margin_s = top.Number("return_home_margin_s", false, c.return_home_margin_s);
  top.Finish();
  const Status valid = c.Validate();
  if (!valid) throw InputError(file + ": " + valid.error().message);
  return c;
}

}  // namespace

CaricConfig CaricConfig::Reference() {
  CaricConfig c;
  c.roster_complete_when_all_reported = false;
  c.task_area = TaskAreaConfig::Reference();
  c.astar = NoCornerCutting(search::AStarConfig::Reference());
  c.transfer_max_expansions = 1000;
  c.region_split = RegionSplit::kEqual;
  c.layer_search = NoCornerCutting(search::LayerSearchConfig::Reference());
  c.entry_order = search::EntryOrderConfig::Reference();
  c.layer_stride = 4;
  c.yield_rule = YieldRule::kBlockAll;
  c.separation_m = 0.0;
  return c;
}

Status CaricConfig::Validate() const {
  std::ostringstream s;
  const auto fail = [&](const std::string& what) -> Status { return Error{"caric config: " + what}; };
  if (const Status m = map.Validate(); !m) return fail(m.error().message);
  if (const Status t = task_area.Validate(); !t) return fail(t.error().message);
  if (const Status a = astar.Validate(); !a) return fail(a.error().message);
  if (!(roster_timeout_s > 0)) return fail("roster_timeout_s must be > 0");
  if (!(assignment_repeat_period_s > 0)) return fail("assignment_repeat_period_s must be > 0");
  if (transfer_max_expansions <= 0 || return_home_max_expansions <= 0) return fail("expansion limits must be > 0");
  if (!(clearance_search_share > 0 && clearance_search_share <= 1))
    return fail("clearance_search_share must be in (0, 1]");
  if (!(command_retry_period_s > 0) || !(command_give_up_s > 0)) return fail("command periods must be > 0");
  if (!(explorer_region_weight > 0 && explorer_region_weight <= 1))
    return fail("explorer_region_weight must be in (0, 1]");
  if (!(teammate_lost_after_s > 0) || !(leader_lost_after_s > 0)) return fail("lost-teammate times must be > 0");
  if (!(lidar_silent_after_s > 0)) return fail("lidar_silent_after_s must be > 0");
  if (entry_max_layers < 1) return fail("entry_max_layers must be >= 1");
  if (layer_stride < 1) return fail("layer_stride must be >= 1");
  if (!(gimbal_aim_tolerance_rad > 0)) return fail("gimbal_aim_tolerance_rad must be > 0");
  if (!(gimbal_visit_timeout_s > 0)) return fail("gimbal_visit_timeout_s must be > 0");
  if (!(gimbal_pitch_limit_rad > 0) || !(gimbal_yaw_limit_rad > 0)) return fail("gimbal limits must be > 0");
  if (!(cruise_speed_mps > 0)) return fail("cruise_speed_mps must be > 0");
  if (!(velocity_mode_beyond_m > 0)) return fail("velocity_mode_beyond_m must be > 0");
  if (!(replan_period_s > 0) || !(intent_period_s > 0)) return fail("periods must be > 0");
  if (follow_distance_voxels < 1) return fail("follow_distance_voxels must be >= 1");
  if (!(home_height_m >= 0) || !(explorer_home_raise_m >= 0) || !(photographer_home_raise_m >= 0))
    return fail("home heights must be >= 0");
  if (!(return_home_margin_s >= 0)) return fail("return_home_margin_s must be >= 0");
  if (!(separation_m >= 0 && separation_m <= 50)) return fail("separation_m must be in [0, 50]");
  if (!(takeoff_clearance_m >= 0)) return fail("takeoff_clearance_m must be >= 0");
  if (!(takeoff_wait_max_s > 0) || !(takeoff_climb_max_s > 0)) return fail("take-off times must be > 0");
  if (!(takeoff_listen_s >= 0) || !(takeoff_vertical_gap_m > 0))
    return fail("takeoff_listen_s must be >= 0 and takeoff_vertical_gap_m > 0");
  if (!(transfer_stall_s > 0)) return fail("transfer_stall_s must be > 0");
  if (!(separation_hold_max_s > 0)) return fail("separation_hold_max_s must be > 0");
  if (!(relay_period_s > 0)) return fail("relay_period_s must be > 0");
  if (!(assignment_wait_max_s > 0)) return fail("assignment_wait_max_s must be > 0");
  return Ok{};
}

Expected<CaricConfig> LoadCaricConfig(const std::filesystem::path& path) {
  return LoadYamlConfig(path.string(), ParseNode);
}

Expected<CaricConfig> ParseCaricConfig(const std::string& yaml_text, const std::string& file_name) {
  return ParseYamlConfig(yaml_text, file_name, ParseNode);
}

}  // namespace si::caric
