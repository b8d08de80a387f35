#include "peers/peer_config.h"

#include <cmath>

#include "core/strict_yaml.h"

namespace si::peers {
namespace {

FrontierPlannerConfig ParseNode(const YAML::Node& root, const std::string& file, FrontierPlannerConfig c) {
  StrictYamlMap m(root, file, "");
  if (m.Has("gimbal")) {
    const std::string aim = m.String("gimbal", true, "");
    if (aim == "heading") {
      c.gimbal = GimbalAim::kHeading;
    } else if (aim == "surface") {
      c.gimbal = GimbalAim::kSurface;
    } else {
      throw m.Fail(m.node()["gimbal"], "key 'gimbal': '" + aim + "' is neither 'heading' nor 'surface'");
    }
  }
  auto number = [&](const char* key, double& field) { field = m.Number(key, false, field); };
  number("surface_range_m", c.surface_range_m);
  number("surface_period_s", c.surface_period_s);
  number("cruise_speed_mps", c.cruise_speed_mps);
  number("takeoff_altitude_m", c.takeoff_altitude_m);
  number("takeoff_peer_gap_m", c.takeoff_peer_gap_m);
  number("approach_stuck_radius_m", c.approach_stuck_radius_m);
  number("deaf_after_s", c.deaf_after_s);
  number("deaf_band_min_m", c.deaf_band_min_m);
  number("deaf_band_gap_m", c.deaf_band_gap_m);
  number("replan_period_s", c.replan_period_s);
  number("target_timeout_s", c.target_timeout_s);
  number("separation_m", c.separation_m);
  number("end_hold_s", c.end_hold_s);
  c.map.clearance_voxels = m.Integer("clearance_voxels", c.map.clearance_voxels);
  c.viewpoints.unknown_outside_scope_safe =
      m.Bool("unknown_outside_scope_safe", c.viewpoints.unknown_outside_scope_safe);
  m.Finish();
  return c;
}

}  // namespace

Expected<FrontierPlannerConfig> LoadPeerConfig(const std::filesystem::path& path, const FrontierPlannerConfig& base) {
  return LoadYamlConfig(path.string(),
                        [&](const YAML::Node& root, const std::string& file) { return ParseNode(root, file, base); });
}

Expected<FrontierPlannerConfig> ParsePeerConfig(const std::string& yaml_text, const std::string& file_name,
                                                const FrontierPlannerConfig& base) {
  return ParseYamlConfig(yaml_text, file_name,
                         [&](const YAML::Node& root, const std::string& file) { return ParseNode(root, file, base); });
}

Status ValidatePeerConfig(const FrontierPlannerConfig& c) {
  const auto fail = [](const std::string& what) -> Status { return Error{"peer config: " + what}; };
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!positive(c.cruise_speed_mps) || c.cruise_speed_mps > 20.0) return fail("cruise_speed_mps must be in (0, 20]");
  if (!positive(c.surface_range_m) || c.surface_range_m > 50.0) return fail("surface_range_m must be in (0, 50]");
  if (!positive(c.surface_period_s) || !positive(c.replan_period_s) || !positive(c.target_timeout_s))
    return fail("the periods must be > 0");
  if (!non_negative(c.takeoff_altitude_m) || !non_negative(c.separation_m) || !non_negative(c.end_hold_s) ||
      !non_negative(c.takeoff_peer_gap_m) || !non_negative(c.approach_stuck_radius_m) ||
      !non_negative(c.deaf_after_s) || !non_negative(c.deaf_band_min_m) || !non_negative(c.deaf_band_gap_m))
    return fail(
        "takeoff_altitude_m, takeoff_peer_gap_m, approach_stuck_radius_m, separation_m, end_hold_s and the deaf_* "
        "values must be >= 0");
  if (c.map.clearance_voxels < 0 || c.map.clearance_voxels > 5) return fail("clearance_voxels must be in 0..5");
  return Ok{};
}

}  // namespace si::peers
