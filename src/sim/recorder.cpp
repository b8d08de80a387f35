#include "sim/recorder.h"

#include <algorithm>

#include "sim/fleet.h"
#include "sim/model.h"
#include "sim/replay.h"
#include "sim/state.h"

namespace si::sim {
namespace {

constexpr std::size_t kReplayLidarPointsPerScan = 64;

void SampleLidar(const LidarScan& scan, std::vector<Vec3f>& out) {
  if (scan.points_W_m.empty()) return;
  const std::size_t stride = std::max<std::size_t>(1, scan.points_W_m.size() / kReplayLidarPointsPerScan);
  for (std::size_t i = 0; i < scan.points_W_m.size(); i += stride) out.push_back(scan.points_W_m[i].cast<float>());
}

ReplayFrame MakeFrame(const State& state, Tick mission_ticks, std::vector<double>& last_record) {
  ReplayFrame frame;
  frame.time_s = TicksToSeconds(mission_ticks);
  frame.score = state.board.GcsScore();
  for (const VehicleSimState& v : state.vehicles) {
    frame.vehicles.push_back(ReplayVehicle{v.body.position_m, v.body.yaw_rad, v.body.roll_rad, v.body.pitch_rad,
                                           v.gimbal.pitch_rad, v.gimbal.yaw_rad, v.alive, v.status});
  }
  const auto& record = state.board.GcsRecord();
  for (std::size_t p = 0; p < record.size(); ++p) {
    if (record[p] != last_record[p]) {
      frame.detections.push_back(ReplayDetection{static_cast<std::uint32_t>(p), static_cast<float>(record[p])});
      last_record[p] = record[p];
    }
  }
  frame.links = state.topology.Pairs();
  return frame;
}

}  // namespace

Recorder::Recorder(const Model& model, ProgressCallback progress, ReplayWriter* replay)
    : progress_(std::move(progress)),
      replay_(replay),
      last_frame_record_(model.scenario->interest_points().size(), 0.0) {}

void Recorder::AfterStep(const Model& model, const State& state) {
  if (replay_ != nullptr) {
    for (const std::size_t i : state.scanned) SampleLidar(state.mailboxes[i + 1].scans.back(), lidar_points_);
  }
  if (!state.started()) return;
  const Tick mission_ticks = state.tick - 1 - state.start_tick;
  if (mission_ticks % kTimelinePeriodTicks == 0) {
    timeline_.emplace_back(TicksToSeconds(mission_ticks), state.board.GcsScore());
    if (progress_) progress_(TicksToSeconds(mission_ticks), model.time_limit_s, state.board.GcsScore());
  }
  if (replay_ != nullptr && mission_ticks % kReplayPeriodTicks == 0) {
    ReplayFrame frame = MakeFrame(state, mission_ticks, last_frame_record_);
    frame.lidar_points = std::move(lidar_points_);
    lidar_points_.clear();
    replay_->Write(frame);
  }
}

MissionResult Recorder::Result(const Model& model, const State& state, std::vector<float>& planner_tick_ms,
                               double wall_time_s) const {
  const Scenario& scenario = *model.scenario;
  MissionResult r;
  r.scenario = scenario.name();
  r.strategy = model.config.strategy;
  FleetSize fleet;
  for (const ModelVehicle& v : model.vehicles) ++(v.spawn.role == Role::kExplorer ? fleet.explorers : fleet.photographers);
  r.fleet = FleetName(fleet);
  r.seed = model.config.seed;
  r.comm_mode = CommModeName(model.config.comm_mode);
  r.time_limit_s = model.time_limit_s;
  r.mission_start_s = TicksToSeconds(state.start_tick);
  r.score = state.board.GcsScore();
  r.max_score = static_cast<double>(scenario.interest_points().size());
  r.points_detected = state.board.GcsPointsDetected();
  r.collisions = state.collisions;
  r.min_separation_m = state.min_separation_m;
  r.faults = state.faults;
  r.planner_errors = state.planner_errors;
  r.comm_bytes = state.comm_bytes;
  r.timeline = timeline_;
  r.warnings = state.warnings;
  for (std::size_t i = 0; i < state.vehicles.size(); ++i) {
    const VehicleSimState& v = state.vehicles[i];
    VehicleResult vr = v.result;
    vr.alive = v.alive;
    vr.final_position_m = v.body.position_m;
    vr.ended_home =
        vr.alive && (vr.final_position_m - model.vehicles[i].spawn.position_m).head<2>().norm() < kHomeRadius_m;
    vr.final_speed_mps = v.body.velocity_mps.norm();
    vr.ended_still = vr.alive && vr.final_speed_mps < kStillSpeed_mps;
    for (double s : state.board.VehicleRecord(i)) vr.best_record_sum += s;
    r.vehicles_alive += vr.alive ? 1 : 0;
    if (vr.rejected_setpoints > 0) {
      r.warnings.push_back("vehicle '" + vr.name + "': " + std::to_string(vr.rejected_setpoints) +
                           " non-finite commands rejected");
    }
    r.vehicles.push_back(vr);
  }
  r.wall_time_s = wall_time_s;
  r.real_time_factor = wall_time_s > 0 ? model.time_limit_s / wall_time_s : 0.0;
  r.profile = state.profile;
  r.profile.planner_ticks = planner_tick_ms.size();
  if (!planner_tick_ms.empty()) {
    const auto quantile = [&](double q) {
      const auto k = static_cast<std::size_t>(q * static_cast<double>(planner_tick_ms.size() - 1));
      std::nth_element(planner_tick_ms.begin(), planner_tick_ms.begin() + static_cast<std::ptrdiff_t>(k),
                       planner_tick_ms.end());
      return static_cast<double>(planner_tick_ms[k]);
    };
    r.profile.planner_tick_median_ms = quantile(0.5);
    r.profile.planner_tick_p99_ms = quantile(0.99);
    r.profile.planner_tick_max_ms =
        static_cast<double>(*std::max_element(planner_tick_ms.begin(), planner_tick_ms.end()));
  }
  return r;
}

}  // namespace si::sim
