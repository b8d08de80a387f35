#include "sim/physics.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "sim/model.h"
#include "sim/state.h"

namespace si::sim {
namespace {

bool CylindersTouch(const VerticalCylinder& a, const VerticalCylinder& b) {
  const double dz = std::abs(a.center_m.z() - b.center_m.z());
  const double dxy = (a.center_m.head<2>() - b.center_m.head<2>()).norm();
  return dz <= a.half_height_m + b.half_height_m && dxy <= a.radius_m + b.radius_m;
}

// Distance to the mesh looked up around a body (beyond it, the ball is capped there).
constexpr double kClearanceLookup_m = 10.0;
constexpr double kClearanceMargin_m = 1e-3;  // against rounding: the skip must never be wrong

// False only when the body certainly does not touch the structure: it lies inside the ball, free of
// mesh, found at the last look-up (the whole cylinder is within hypot(r, h) of its centre). Otherwise
// the exact test must run; when the body is not near anything, a new ball is looked up around it.
// The ball counts the ground too, which the exact test ignores: the skip stays conservative.
bool MayTouchStructure(const Model& model, VehicleSimState& v, const VerticalCylinder& body) {
  const double reach_m = std::hypot(body.radius_m, body.half_height_m) + kClearanceMargin_m;
  if (v.clear_m > 0.0 && (body.center_m - v.clear_at_m).norm() + reach_m < v.clear_m) return false;
  const std::optional<double> nearest = model.caster->ClosestDistance(body.center_m, kClearanceLookup_m);
  v.clear_at_m = body.center_m;
  v.clear_m = nearest ? *nearest : kClearanceLookup_m;
  return reach_m >= v.clear_m;
}

bool Airborne(const VehicleSimState& v) { return v.body.position_m.z() > kAirborneHeight_m + 1e-6; }

void Kill(const Model& model, State& state, std::size_t i, const std::string& other) {
  VehicleSimState& v = state.vehicles[i];
  v.alive = false;
  state.collisions.push_back(
      CollisionEvent{state.mission_time_s(), model.vehicles[i].spawn.name, other, v.body.position_m});
}

}  // namespace

void StepVehicles(const Model& model, State& state) {
  const Tick tick = state.tick;
  const bool control = tick % kControllerPeriodTicks == 0;
  const bool gimbal = tick % kGimbalPeriodTicks == 0;
  for (std::size_t i = 0; i < state.vehicles.size(); ++i) {
    const ModelVehicle& m = model.vehicles[i];
    VehicleSimState& v = state.vehicles[i];
    if (v.alive && control) {
      const bool fresh = v.setpoint && tick - v.setpoint_tick <= kCommandTimeoutTicks;
      m.dynamics.Control(fresh ? &*v.setpoint : nullptr, v.body, v.controller);
    }
    if (v.alive && gimbal) {
      const bool fresh = v.gimbal_command && tick - v.gimbal_command_tick <= kCommandTimeoutTicks;
      m.gimbal.Update(fresh ? &*v.gimbal_command : nullptr, v.gimbal);
    }
    const Vec3 before = v.body.position_m;
    m.dynamics.Step(kPhysicsStep_s, v.alive, v.controller, v.body);
    if (v.alive) {
      m.gimbal.Step(kPhysicsStep_s, v.gimbal);
      v.result.distance_m += (v.body.position_m - before).norm();
      v.result.max_climb_m = std::max(v.result.max_climb_m, v.body.position_m.z() - m.spawn.position_m.z());
      v.result.max_departure_m =
          std::max(v.result.max_departure_m, (v.body.position_m - m.spawn.position_m).head<2>().norm());
    }
  }
}

void DetectCollisions(const Model& model, State& state) {
  for (std::size_t i = 0; i < state.vehicles.size(); ++i) {
    if (!state.vehicles[i].alive || !Airborne(state.vehicles[i])) continue;
    const VerticalCylinder body = BodyOf(model, state, i);
    if (MayTouchStructure(model, state.vehicles[i], body) && model.caster->Overlaps(body)) {
      Kill(model, state, i, "structure");
      continue;
    }
    if (CylindersTouch(body, model.gcs_body)) {
      Kill(model, state, i, "gcs");
      continue;
    }
    for (std::size_t j = i + 1; j < state.vehicles.size(); ++j) {
      if (state.vehicles[j].alive && CylindersTouch(body, BodyOf(model, state, j))) {
        Kill(model, state, i, model.vehicles[j].spawn.name);
        Kill(model, state, j, model.vehicles[i].spawn.name);
        break;
      }
    }
  }
}

void TrackBoxes(const Model& model, State& state) {
  const auto& boxes = model.scenario->boxes();
  for (VehicleSimState& v : state.vehicles) {
    if (!v.alive) continue;
    for (std::size_t b = 0; b < boxes.size(); ++b) {
      if (!boxes[b].Contains(v.body.position_m)) continue;
      auto& entered = v.result.boxes_entered;
      const int index = static_cast<int>(b);
      if (std::find(entered.begin(), entered.end(), index) == entered.end()) {
        entered.insert(std::upper_bound(entered.begin(), entered.end(), index), index);
      }
    }
  }
}

void TrackNearMisses(const Model& model, State& state) {
  const OverlapOptions ground;  // the collision test's notion of ground
  for (std::size_t i = 0; i < state.vehicles.size(); ++i) {
    VehicleSimState& v = state.vehicles[i];
    if (!v.alive) continue;
    if (Airborne(v)) {
      const std::optional<double> d =
          model.caster->ClosestDistance(v.body.position_m, kNearMissRange_m, ground.ground_tolerance_m);
      if (d) v.result.min_structure_distance_m = std::min(v.result.min_structure_distance_m, *d);
    }
    for (std::size_t j = i + 1; j < state.vehicles.size(); ++j) {
      const VehicleSimState& w = state.vehicles[j];
      if (!w.alive || !Airborne(v) || !Airborne(w)) continue;
      state.min_separation_m = std::min(state.min_separation_m, (v.body.position_m - w.body.position_m).norm());
    }
  }
}

bool AnyTakeoff(const State& state) {
  return std::any_of(state.vehicles.begin(), state.vehicles.end(), [](const VehicleSimState& v) {
    return v.alive && v.body.position_m.z() > kAirborneHeight_m && v.body.velocity_mps.norm() > kTakeoffSpeed_mps;
  });
}

}  // namespace si::sim
