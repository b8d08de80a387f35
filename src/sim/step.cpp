#include "sim/step.h"

#include <chrono>
#include <cmath>
#include <string>

#include "sim/faults.h"
#include "sim/message_bus.h"
#include "sim/model.h"
#include "sim/physics.h"
#include "sim/sensors.h"
#include "sim/state.h"

namespace si::sim {
namespace {

using Clock = std::chrono::steady_clock;

// Adds the wall time since `from` to `total_s` and restarts the clock.
void Lap(Clock::time_point& from, double& total_s) {
  const auto now = Clock::now();
  total_s += std::chrono::duration<double>(now - from).count();
  from = now;
}

bool Finite(const Setpoint& s) {
  return s.position_m.allFinite() && s.velocity_mps.allFinite() && s.acceleration_mps2.allFinite() &&
         std::isfinite(s.yaw_rad);
}

bool Finite(const GimbalCommand& g) { return std::isfinite(g.pitch) && std::isfinite(g.yaw); }

void ApplyInput(const Model& model, State& state, std::size_t node, NodeInput& input) {
  VehicleSimState* v = node == 0 ? nullptr : &state.vehicles[node - 1];
  if (input.failure) {
    state.planner_errors.push_back(PlannerError{state.mission_time_s(), model.roster[node].name, *input.failure});
    if (v != nullptr) {
      v->result.planner_error = *input.failure;
      v->setpoint.reset();  // hold from now on
      v->gimbal_command.reset();
    }
    return;
  }
  if (v != nullptr && !input.status.empty()) v->status = std::move(input.status);
  if (v != nullptr && input.setpoint) {
    if (Finite(*input.setpoint)) {
      v->setpoint = input.setpoint;
      v->setpoint_tick = state.tick;
    } else {
      ++v->result.rejected_setpoints;
    }
  }
  if (v != nullptr && input.gimbal) {
    if (Finite(*input.gimbal)) {
      v->gimbal_command = input.gimbal;
      v->gimbal_command_tick = state.tick;
    } else {
      ++v->result.rejected_setpoints;
    }
  }
  if (!input.outbox.empty()) RouteMessages(model, state, node, std::move(input.outbox));
}

}  // namespace

bool TickNeedsPreparation(const State& state) {
  return state.tick % kTopologyPeriodTicks == 0 || state.tick % kLidarPeriodTicks == 0;
}

void PrepareTick(const Model& model, State& state) {
  if (state.prepared_tick == state.tick) return;
  state.prepared_tick = state.tick;
  auto lap = Clock::now();
  if (state.tick % kTopologyPeriodTicks == 0) {
    UpdateTopology(model, state);
    Lap(lap, state.profile.topology_s);
  }
  if (state.tick % kLidarPeriodTicks == 0) {
    CastLidars(model, state);
    Lap(lap, state.profile.lidar_s);
  }
}

void Step(const Model& model, State& state, Inputs inputs) {
  TimeProfile& profile = state.profile;
  PrepareTick(model, state);
  auto lap = Clock::now();

  for (std::size_t n = 0; n < inputs.nodes.size() && n < model.roster.size(); ++n) {
    ApplyInput(model, state, n, inputs.nodes[n]);
  }
  StepVehicles(model, state);
  Lap(lap, profile.rest_s);
  DetectCollisions(model, state);
  Lap(lap, profile.collision_s);

  if (state.tick % kLidarPeriodTicks == 0) {
    DeliverLidarScans(model, state);
    Lap(lap, profile.lidar_s);
  } else {
    state.scanned.clear();
  }
  if (model.config.depth_camera.enabled && state.tick % model.depth_period_ticks == 0) {
    RenderDepthImages(model, state);
    Lap(lap, profile.depth_s);
  }
  if (state.started() && state.tick % kCapturePeriodTicks == 0) {
    CaptureImages(model, state);
    TrackBoxes(model, state);
    TrackNearMisses(model, state);
    Lap(lap, profile.capture_s);
  }
  ApplyFaults(model, state);
  if (!state.started() && (AnyTakeoff(state) || state.tick >= model.max_wait_ticks)) state.start_tick = state.tick;
  Lap(lap, profile.rest_s);
  ++state.tick;
}

}  // namespace si::sim
