#pragma once
// The vehicles' motion and what it runs into (docs/caric-rules.md §3, §4, §6, §10): the 20 Hz
// controller and gimbal updates, one physics step of every body, the collision rules, and the
// bookkeeping that follows the true positions (boxes entered, near misses, take-off).

#include <cstddef>

namespace si::sim {

struct Model;
struct State;

// At controller / gimbal ticks, turns each alive vehicle's last command (if it is at most 0.1 s old;
// else a hold) into thrust and gimbal rates; then integrates every body over one 2.5 ms step (a dead
// vehicle falls) and adds the distance flown.
void StepVehicles(const Model& model, State& state);

// Kills every airborne alive vehicle whose body touches the structure, the GCS or another alive
// vehicle (both die then), and records the collision.
void DetectCollisions(const Model& model, State& state);

// Adds to each alive vehicle's result the inspection boxes its true position is inside.
void TrackBoxes(const Model& model, State& state);

// The near misses so far: each airborne alive vehicle's distance to the structure (ground excluded) and
// the closest pair of airborne alive vehicles, both within kNearMissRange_m.
void TrackNearMisses(const Model& model, State& state);

// True if some alive vehicle is airborne (z > 0.1 m) and moving (> 0.1 m/s): the mission clock starts.
bool AnyTakeoff(const State& state);

}  // namespace si::sim
