#pragma once
// Take-off of a `caric` UAV as a protocol (issue 25): vehicles spawn 1.0-1.5 m apart, closer than two
// bodies plus a margin, and the old rule (everyone climbs at once to its home) left an explorer
// yielding to the photographers beside it while they held for it (random:7). Now:
//  - every vehicle waits on the ground (not airborne: it cannot collide) while its climb column is not
//    clear: a vehicle that ranks higher (explorers first, then names) and is still on the ground within
//    takeoff_clearance_m of its spawn lifts first; an airborne vehicle below the climb height within
//    the clearance plus a voxel must move off first (it may be passing by);
//  - a photographer also waits until it has a team and its leader has moved off beyond the follow
//    distance (unless it already has a command past following);
//  - each wait is bounded (takeoff_wait_max_s): then only airborne vehicles that the climbing body
//    would touch (kTakeoffContact_m) still count, and the climb stops takeoff_vertical_gap_m below
//    the lowest of them (or waits while that is too low);
//  - the climb itself goes straight up the column to the home height, bounded by takeoff_climb_max_s.
// Only the vehicle's own state and what it heard (PositionReports) go in. A vehicle first listens
// takeoff_listen_s; one that starts in the air skips all this.

#include "caric/caric_vehicle_state.h"
#include "sim/planner.h"

namespace si::caric {

// A vehicle higher than this above its own spawn height is airborne (the simulator: 0.1 m over the ground).
inline constexpr double kTakeoffAirborne_m = 0.3;
// A vehicle that starts higher than this is in the air already (hand-made worlds): no take-off.
inline constexpr double kTakeoffStartedAirborne_m = 1.0;
// Two CARIC bodies (radius 0.63 m) touch closer than this between their vertical axes (with 2 cm).
inline constexpr double kTakeoffContact_m = 1.28;

// Why a vehicle still on the ground may not lift now (for the replay's status), or nullptr when it may;
// `climb_to_z_m` gets the height to climb to.
const char* TakeoffBlocker(const CaricVehicle& v, double& climb_to_z_m);

// One tick of take-off: on the ground or climbing it sets the setpoint and returns true (the phase
// handlers and the path following do not run this tick); once climbed it returns false for good.
bool StepTakeoff(CaricVehicle& v, sim::PlannerOutput& out);

}  // namespace si::caric
