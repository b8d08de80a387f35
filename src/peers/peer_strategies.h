#pragma once
// The peer strategies as the strategy table (strategies/registry.h) makes them: FUEL-like `frontier`
// (4.5 m depth camera, line-of-sight comm), `frontier-plus` (the lidar's range, unlimited comm) and
// RACER-like `racer-plus`, each with the capture gimbal along the heading or (`-surface` rows) at the
// nearest mapped surface. The GCS idles; every vehicle explores and photographs.

#include <filesystem>
#include <optional>

#include "core/error.h"
#include "peers/frontier_explorer.h"
#include "sim/depth_camera.h"
#include "sim/planner.h"

namespace si::peers {

struct RacerPlannerConfig;

// The depth camera every UAV of a peer strategy carries: FUEL's 80 x 64 deg, 64 x 48 px, with the
// range and rate of `frontier` (4.5 m, 5 Hz) or of the "+" variants (50 m, 2 Hz), fixed to the body.
sim::DepthCameraConfig PeerDepthCamera(bool plus);

// `base` with the gimbal aim `aim`, then the keys of `config_file` (peer_config.h) when given; validated.
Expected<sim::PlannerFactory> MakeFrontierFactory(FrontierPlannerConfig base, GimbalAim aim,
                                                  const std::optional<std::filesystem::path>& config_file);
Expected<sim::PlannerFactory> MakeRacerFactory(GimbalAim aim, const std::optional<std::filesystem::path>& config_file);

}  // namespace si::peers
