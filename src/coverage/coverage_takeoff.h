#pragma once
// The take-off of a `coverage` vehicle as a protocol (issue 26 section 2): spawns are 1.0-1.5 m apart,
// closer than two bodies (1.26 m) plus a margin, and structure may stand over a spawn.
//  - On the ground a vehicle listens takeoff_listen_s (the neighbours' beacons come in), then lifts
//    only when its climb column (takeoff_clearance_m around its spawn) is clear: no vehicle earlier in
//    the roster still on the ground there wanting to lift (its beacon's phase: start or take-off), and
//    no vehicle in the air there below this one's home height plus takeoff_vertical_gap_m (it is
//    climbing or hovering in the column, and leaves it first).
//  - It climbs only through its map: never to within the map's clearance under an occupied voxel
//    (an explorer's own lidar, a photographer's explorer's shared map), and, near a box, only through
//    voxels seen free. After takeoff_wait_max_s on the ground only the vehicles its body would touch
//    on the way up still count (the climb stops takeoff_vertical_gap_m under them), and space nobody
//    has seen is climbed through slowly (takeoff_slow_climb_mps) if nothing there is known occupied.
//  - It leaves the column (the take-off ends) at its target height, once no other vehicle in the air
//    within the clearance is within the vertical gap of it; or after takeoff_climb_max_s, wherever it is.
// Only the vehicle's own state, its map and the beacons it heard go in. The rule is the separation of
// the take-off (CoveragePilot::KeepSeparation leaves vehicles on the ground or in their column to it).

#include "coverage/coverage_vehicle_state.h"
#include "sim/planner.h"

namespace si::coverage {

// A vehicle higher than this above its spawn is in the air (the simulator rests it 0.1 m over the ground).
inline constexpr double kAirborneAboveSpawn_m = 0.3;
// Two bodies (radius 0.63 m) touch closer than this between their vertical axes (with 2 cm).
inline constexpr double kBodiesTouch_m = 1.28;

// Why a vehicle on the ground may not lift now, or nullptr when it may; `climb_to_z_m` gets the height
// its climb may reach now.
const char* TakeoffBlocker(const CoverageVehicle& v, double& climb_to_z_m);

// One tick of the take-off: the setpoint (pressed onto the ground, or up the column); true once it is
// over (the vehicle may leave its column).
bool StepTakeoff(CoverageVehicle& v, sim::PlannerOutput& out);

}  // namespace si::coverage
