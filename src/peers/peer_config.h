#pragma once
// A peer's `--strategy-config` file (`frontier`, `frontier-plus`, `racer-plus` and their `-surface`
// rows): a strict YAML mapping over the defaults of that row, e.g.
//
//   gimbal: surface          # heading (default) | surface: where the capture camera looks
//   surface_range_m: 10      # surface: the farthest surface it aims at
//   cruise_speed_mps: 2.0
//
// Keys: gimbal, surface_range_m, surface_period_s, cruise_speed_mps, takeoff_altitude_m, takeoff_peer_gap_m,
// approach_stuck_radius_m, replan_period_s, target_timeout_s, separation_m, end_hold_s, clearance_voxels,
// unknown_outside_scope_safe.

#include <filesystem>
#include <string>

#include "core/error.h"
#include "peers/frontier_explorer.h"

namespace si::peers {

// `base` with the file's keys applied; errors name the file, the line and the key.
Expected<FrontierPlannerConfig> LoadPeerConfig(const std::filesystem::path& path, const FrontierPlannerConfig& base);
Expected<FrontierPlannerConfig> ParsePeerConfig(const std::string& yaml_text, const std::string& file_name,
                                                const FrontierPlannerConfig& base);
// Speeds and periods > 0 (finite), surface_range_m in (0, 50] (the search visits its cube of voxels),
// waits >= 0, clearance in 0..5.
Status ValidatePeerConfig(const FrontierPlannerConfig& config);

}  // namespace si::peers
