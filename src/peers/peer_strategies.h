#pragma once
// The peer strategies as the strategy table (planners/registry.h) makes them: FUEL-like `frontier`
// (4.5 m depth camera, line-of-sight comm), `frontier-plus` (the lidar's range, unlimited comm) and
// RACER-like `racer-plus`. The GCS idles; every vehicle explores and photographs.

#include "sim/depth_camera.h"
#include "sim/mission.h"

namespace si::peers {

struct FrontierPlannerConfig;
struct RacerPlannerConfig;

// The depth camera every UAV of a peer strategy carries: FUEL's 80 x 64 deg, 64 x 48 px, with the
// range and rate of `frontier` (4.5 m, 5 Hz) or of the "+" variants (50 m, 2 Hz).
sim::DepthCameraConfig PeerDepthCamera(bool plus);

sim::PlannerFactory MakeFrontierFactory(const FrontierPlannerConfig& config);
sim::PlannerFactory MakeRacerFactory(const RacerPlannerConfig& config);

}  // namespace si::peers
