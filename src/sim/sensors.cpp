#include "sim/sensors.h"

#include <tbb/parallel_for.h>

#include "sim/model.h"
#include "sim/state.h"

namespace si::sim {

void ScanLidars(const Model& model, State& state) {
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
  for (const std::size_t i : state.scanned) state.mailboxes[i + 1].scans.emplace_back();
  tbb::parallel_for(std::size_t{0}, state.scanned.size(), [&](std::size_t k) {
    const std::size_t i = state.scanned[k];
    const VehicleState& body = state.vehicles[i].body;
    model.lidar.Scan(*model.caster, body.R_world_body(), body.position_m, t, state.mailboxes[i + 1].scans.back());
  });
  state.profile.lidar_rays += state.scanned.size() * static_cast<std::size_t>(model.lidar.RaysPerScan());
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
    const CameraPose pose = ComputeCameraPose(v.body, v.gimbal, camera);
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
