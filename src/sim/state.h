#pragma once
// sim::State: everything of a mission that changes as it runs — each vehicle's body, controller,
// gimbal, last commands and counters; what each node will find at its next planner tick; the comm
// graph; the score records; the events so far. A plain copyable value: a test can fork a state and
// step both copies. Step (sim/step.h) and the functions it calls change it; the planner host only
// empties the mailboxes it hands to the planners (and adds to the profile).

#include <optional>
#include <vector>

#include "sim/clock.h"
#include "sim/comms.h"
#include "sim/depth_camera.h"
#include "sim/gimbal.h"
#include "sim/lidar.h"
#include "sim/messages.h"
#include "sim/result.h"
#include "sim/scoring.h"
#include "sim/vehicle.h"

namespace si::sim {

struct Model;

constexpr double kAirborneHeight_m = 0.1;
constexpr double kTakeoffSpeed_mps = 0.1;

struct VehicleSimState {
  VehicleState body;
  ControllerState controller;
  GimbalState gimbal;
  std::optional<Setpoint> setpoint;  // the last accepted command, and the tick it came
  Tick setpoint_tick = 0;
  std::optional<GimbalCommand> gimbal_command;
  Tick gimbal_command_tick = 0;
  bool alive = true;
  std::string status;    // what its planner last reported (PlannerOutput::status)
  VehicleResult result;  // the per-vehicle counters of the result (distance, bytes, boxes, ...)
  // Scratch of the sensors: this vehicle's lidar rays and their hit distances at the current scan, its
  // captures at the current capture tick.
  std::vector<Ray> lidar_cast_rays;           // the scan's rays in Lidar::CastOrder (BuildCastRays)
  std::vector<double> lidar_cast_distances_m;  // their hit distances, in that order
  VehicleState lidar_pose;  // the body when the scan was cast
  std::vector<PointScore> captured;
  std::size_t capture_rays = 0;
  // Collision scratch: at clear_at_m nothing of the mesh was nearer than clear_m (-1: unknown), so a
  // body that stays well inside that ball cannot touch the structure.
  Vec3 clear_at_m = Vec3::Zero();
  double clear_m = -1.0;
};

// What a node's planner gets at its next tick (sim/planner.h, Observation).
struct NodeMailbox {
  std::vector<Message> inbox;
  std::vector<LidarScan> scans;
  std::vector<DepthImage> depth_images;
};

struct State {
  Tick tick = 0;         // the next tick Step will simulate (ticks stepped so far)
  Tick start_tick = -1;  // the tick the mission clock started, -1 before
  Tick prepared_tick = -1;  // the last tick whose first part was done (PrepareTick, sim/step.h)
  std::vector<VehicleSimState> vehicles;  // as Model::vehicles
  std::vector<NodeMailbox> mailboxes;     // as Model::roster (node 0 is the GCS)
  Topology topology;                      // the comm graph, recomputed at 50 Hz
  ScoreBoard board{0, 0};
  std::vector<CollisionEvent> collisions;
  std::vector<FaultEvent> faults;
  std::vector<PlannerError> planner_errors;
  std::vector<std::string> warnings;
  std::size_t comm_bytes = 0;
  double min_separation_m = kNearMissRange_m;  // MissionResult::min_separation_m so far
  std::vector<std::size_t> scanned;  // vehicles whose lidar scanned at the last lidar tick
  TimeProfile profile;               // wall-clock seconds per part of Step: not deterministic

  [[nodiscard]] bool started() const { return start_tick >= 0; }
  // Mission time of the tick being stepped (`tick`), 0 before the clock starts.
  [[nodiscard]] double mission_time_s() const { return started() ? TicksToSeconds(tick - start_tick) : 0.0; }
};

// The state at tick 0: every vehicle resting at its spawn, alive, no commands, nothing scored.
State MakeInitialState(const Model& model);

// The body cylinder of vehicle i where it is now.
VerticalCylinder BodyOf(const Model& model, const State& state, std::size_t i);

}  // namespace si::sim
