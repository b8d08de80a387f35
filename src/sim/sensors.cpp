#include "sim/sensors.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <span>

#include "sim/model.h"
#include "sim/state.h"

namespace si::sim {
namespace {

// Rays of one parallel piece of a scan (a multiple of the 16-ray packets).
constexpr std::size_t kLidarPieceRays = 16 * 55;

}  // namespace

void CastLidars(const Model& model, State& state) {
  const double t = TicksToSeconds(state.tick);
  const FaultSchedule& faults = model.config.faults;
  state.scanned.clear();
  for (std::size_t i = 0; i < state.vehicles.size(); ++i) {
    if (!state.vehicles[i].alive || !model.vehicles[i].model.has_lidar) continue;
    if (state.started() && !faults.lidar_outages.empty() &&
        LidarStoppedAt(faults, model.vehicles[i].spawn.name, state.mission_time_s())) {
      continue;
    }
    state.scanned.push_back(i);
  }
  // Every scan is cast in pieces, so that the workers share the rays evenly whatever the number of
  // explorers; the pieces write disjoint ranges.
  for (const std::size_t i : state.scanned) {
    VehicleSimState& v = state.vehicles[i];
    model.lidar.BuildCastRays(v.body.R_world_body(), v.body.position_m, t, v.lidar_cast_rays);
    v.lidar_cast_distances_m.resize(v.lidar_cast_rays.size());
    v.lidar_pose = v.body;
  }
  const std::size_t rays = static_cast<std::size_t>(model.lidar.RaysPerScan());
  const std::size_t pieces = (rays + kLidarPieceRays - 1) / kLidarPieceRays;
  tbb::parallel_for(std::size_t{0}, state.scanned.size() * pieces, [&](std::size_t job) {
    VehicleSimState& v = state.vehicles[state.scanned[job / pieces]];
    const std::size_t first = (job % pieces) * kLidarPieceRays;
    const std::size_t count = std::min(kLidarPieceRays, rays - first);
    model.caster->HitDistances(std::span<const Ray>(v.lidar_cast_rays).subspan(first, count),
                               std::span<double>(v.lidar_cast_distances_m).subspan(first, count));
  });
  state.profile.lidar_rays += state.scanned.size() * rays;
}

void DeliverLidarScans(const Model& model, State& state) {
  const double t = TicksToSeconds(state.tick);
  for (const std::size_t i : state.scanned) {
    const VehicleSimState& v = state.vehicles[i];
    LidarScan& scan = state.mailboxes[i + 1].scans.emplace_back();
    model.lidar.AssembleCast(v.lidar_cast_rays, v.lidar_cast_distances_m, v.lidar_pose.R_world_body(),
                             v.lidar_pose.position_m, t, scan);
  }
}

void RenderDepthImages(const Model& model, State& state) {
  const double t = TicksToSeconds(state.tick);
  const CameraConfig& camera = model.scenario->spec().camera;
  for (std::size_t i = 0; i < state.vehicles.size(); ++i) {
    if (state.vehicles[i].alive) state.mailboxes[i + 1].depth_images.emplace_back();
  }
  tbb::parallel_for(std::size_t{0}, state.vehicles.size(), [&](std::size_t i) {
    const VehicleSimState& v = state.vehicles[i];
    if (!v.alive) return;
    const CameraPose pose = ComputeDepthCameraPose(v.body, v.gimbal, camera, model.config.depth_camera.mount);
    RenderDepth(*model.caster, model.config.depth_camera, pose.position_W_m, pose.R_world_cam, t,
                state.mailboxes[i + 1].depth_images.back());
  });
  for (std::size_t i = 0; i < state.vehicles.size(); ++i) {
    if (state.vehicles[i].alive) state.profile.depth_rays += state.mailboxes[i + 1].depth_images.back().depth_m.size();
  }
}

void CaptureImages(const Model& model, State& state) {
  const CameraConfig& camera = model.scenario->spec().camera;
  tbb::parallel_for(std::size_t{0}, state.vehicles.size(), [&](std::size_t i) {
    VehicleSimState& v = state.vehicles[i];
    v.captured.clear();
    v.capture_rays = 0;
    if (!v.alive) return;
    v.capture_rays = model.scorer->Score(ComputeCameraPose(v.body, v.gimbal, camera), v.captured);
  });
  for (std::size_t i = 0; i < state.vehicles.size(); ++i) {
    state.board.RecordCapture(i, state.vehicles[i].captured);
    state.profile.capture_rays += state.vehicles[i].capture_rays;
  }
}

}  // namespace si::sim
