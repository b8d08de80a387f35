#pragma once
// sim::Step: one 2.5 ms tick of the simulator. What the planners decided before the tick comes in as
// Inputs; everything else follows from the model and the state. In order:
//   1. on the state at the start of the tick (PrepareTick):
//      topology and uploads to the GCS (50 Hz)               message_bus.h
//      the lidar scans (10 Hz), cast from the poses at the start of the tick  sensors.h
//   2. the inputs: commands accepted or rejected, planner failures, messages routed over the topology
//   3. controller, gimbal and one physics step; collisions    physics.h
//   4. the lidar scans delivered; depth camera; captures and boxes (10 Hz, once the clock runs)
//   5. faults of the schedule                                 faults.h
//   6. the mission clock starts at the first take-off (or after the longest wait)
// Messages routed at a tick are in their recipients' mailboxes for their next planner tick: every
// message takes at least one tick, whatever the order of the nodes.

#include <optional>
#include <string>
#include <vector>

#include "sim/gimbal.h"
#include "sim/messages.h"
#include "sim/vehicle.h"

namespace si::sim {

struct Model;
struct State;

// What one node's planner decided at this tick (all empty when it did not tick).
struct NodeInput {
  std::optional<Setpoint> setpoint;    // vehicles only; non-finite ones are rejected and counted
  std::optional<GimbalCommand> gimbal;  // vehicles only; likewise
  std::vector<Message> outbox;
  std::string status;  // empty: unchanged
  // The planner threw this: it is stopped, and its vehicle holds from now on (commands and messages
  // of this input are ignored).
  std::optional<std::string> failure;
};

struct Inputs {
  std::vector<NodeInput> nodes;  // empty (nobody decided anything), or one per roster node
};

// Part 1 of the tick state.tick. It reads nothing the planners change and writes nothing they read,
// so a caller may run it while the planners decide; Step does it itself when it was not done.
void PrepareTick(const Model& model, State& state);

// True if PrepareTick has work at state.tick (a topology or a lidar tick).
bool TickNeedsPreparation(const State& state);

void Step(const Model& model, State& state, Inputs inputs);

}  // namespace si::sim
