#include "cyclops/cyclops_config.h"

#include <cmath>

#include "core/strict_yaml.h"

namespace si::cyclops {
namespace {

CyclopsConfig ParseNode(const YAML::Node& root, const std::string& file) {
  StrictYamlMap m(root, file, "");
  CyclopsConfig c;
  auto number = [&](const char* key, double& field) { field = m.Number(key, false, field); };
  number("grid_m", c.grid_m);
  number("world_margin_m", c.world_margin_m);
  number("floor_z_m", c.floor_z_m);
  number("occupancy_voxel_m", c.occupancy_voxel_m);
  c.block_point_cells = m.Bool("block_point_cells", c.block_point_cells);
  c.unseen_blocks = m.Bool("unseen_blocks", c.unseen_blocks);
  c.silent_rays_free = m.Bool("silent_rays_free", c.silent_rays_free);
  c.silent_ray_azimuth_stride = m.Integer("silent_ray_azimuth_stride", c.silent_ray_azimuth_stride);
  number("min_point_z_m", c.min_point_z_m);
  number("overlay_min_z_m", c.overlay_min_z_m);
  number("gcs_period_s", c.gcs_period_s);
  number("lattice_wait_s", c.lattice_wait_s);
  number("route_shrink_m", c.route_shrink_m);
  number("mapping_speed_mps", c.mapping_speed_mps);
  number("broadcast_period_s", c.broadcast_period_s);
  c.merged_change_voxels = m.Integer("merged_change_voxels", c.merged_change_voxels);
  number("explorer_tour_speed_mps", c.explorer_tour_speed_mps);
  number("photographer_tour_speed_mps", c.photographer_tour_speed_mps);
  number("speed_step_mps", c.speed_step_mps);
  number("explorer_speed_floor_mps", c.explorer_speed_floor_mps);
  number("photographer_speed_floor_mps", c.photographer_speed_floor_mps);
  number("velocity_gain", c.velocity_gain);
  number("arrival_radius_m", c.arrival_radius_m);
  number("position_period_s", c.position_period_s);
  number("in_sight_timeout_s", c.in_sight_timeout_s);
  number("home_before_end_s", c.home_before_end_s);
  number("home_way_factor", c.home_way_factor);
  number("retry_period_s", c.retry_period_s);
  number("stuck_yield_s", c.stuck_yield_s);
  number("takeoff_stagger_s", c.takeoff_stagger_s);
  number("takeoff_clearance_m", c.takeoff_clearance_m);
  number("takeoff_wait_max_s", c.takeoff_wait_max_s);
  number("escape_voxel_m", c.escape_voxel_m);
  number("escape_half_width_m", c.escape_half_width_m);
  number("escape_height_m", c.escape_height_m);
  number("escape_speed_mps", c.escape_speed_mps);
  c.escape_lookahead_voxels = m.Integer("escape_lookahead_voxels", c.escape_lookahead_voxels);
  number("escape_ground_margin_m", c.escape_ground_margin_m);
  number("separation_m", c.separation_m);
  number("escape_map_period_s", c.escape_map_period_s);
  number("escape_map_send_until_s", c.escape_map_send_until_s);
  number("map_wait_s", c.map_wait_s);
  m.Finish();
  return c;
}

}  // namespace

Status CyclopsConfig::Validate() const {
  const auto fail = [](const std::string& what) -> Status { return Error{"cyclops config: " + what}; };
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!(grid_m >= 1.0 && grid_m <= 50.0)) return fail("grid_m must be in [1, 50]");
  if (!(occupancy_voxel_m >= 0.25 && occupancy_voxel_m <= 50.0)) return fail("occupancy_voxel_m must be in [0.25, 50]");
  if (!non_negative(world_margin_m) || !non_negative(route_shrink_m)) return fail("margins must be >= 0");
  if (!std::isfinite(floor_z_m) || !std::isfinite(min_point_z_m) || !std::isfinite(overlay_min_z_m))
    return fail("heights must be finite");
  if (!positive(gcs_period_s) || !positive(broadcast_period_s) || !positive(position_period_s) ||
      !positive(in_sight_timeout_s) || !positive(retry_period_s) || !positive(stuck_yield_s))
    return fail("periods must be > 0");
  if (!non_negative(lattice_wait_s) || !non_negative(home_before_end_s) || !non_negative(home_way_factor) ||
      !non_negative(takeoff_stagger_s) || !non_negative(takeoff_clearance_m))
    return fail("waits and the take-off clearance must be >= 0");
  if (!(escape_voxel_m >= 0.25 && escape_voxel_m <= 5.0)) return fail("escape_voxel_m must be in [0.25, 5]");
  if (!positive(escape_half_width_m) || !positive(escape_height_m) || !positive(escape_speed_mps) ||
      !positive(escape_map_period_s))
    return fail("the escape map's sizes, speed and period must be > 0");
  if (4.0 * std::pow(escape_half_width_m / escape_voxel_m, 2) * (escape_height_m / escape_voxel_m) > 2e6)
    return fail("the escape map is too large (escape_half_width_m, escape_height_m, escape_voxel_m)");
  if (escape_lookahead_voxels < 1) return fail("escape_lookahead_voxels must be >= 1");
  if (silent_ray_azimuth_stride < 1 || silent_ray_azimuth_stride > 64)
    return fail("silent_ray_azimuth_stride must be in [1, 64]");
  if (!non_negative(escape_ground_margin_m) || !non_negative(separation_m) || !non_negative(takeoff_wait_max_s) ||
      !non_negative(map_wait_s) || !std::isfinite(escape_map_send_until_s))
    return fail("escape_ground_margin_m, separation_m and the waits must be >= 0");
  if (merged_change_voxels < 0) return fail("merged_change_voxels must be >= 0");
  if (!positive(mapping_speed_mps) || !positive(explorer_tour_speed_mps) || !positive(photographer_tour_speed_mps) ||
      !positive(explorer_speed_floor_mps) || !positive(photographer_speed_floor_mps))
    return fail("speeds must be > 0");
  if (!non_negative(speed_step_mps)) return fail("speed_step_mps must be >= 0");
  if (!positive(velocity_gain) || !positive(arrival_radius_m))
    return fail("velocity_gain and arrival_radius_m must be > 0");
  return Ok{};
}

Expected<CyclopsConfig> LoadCyclopsConfig(const std::filesystem::path& path) {
  return LoadYamlConfig(path.string(), ParseNode);
}

Expected<CyclopsConfig> ParseCyclopsConfig(const std::string& yaml_text, const std::string& file_name) {
  return ParseYamlConfig(yaml_text, file_name, ParseNode);
}

}  // namespace si::cyclops
