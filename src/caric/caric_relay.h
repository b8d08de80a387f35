#pragma once
// Relaying in the `caric` protocol (issue 25): the simulator delivers a message only over a direct line
// of sight and never relays, so a vehicle whose sight of the GCS is blocked at the start (crane's
// sentosa) would never be heard, and never hear its assignment. The vehicles that see both carry it:
//  - a vehicle holding an assignment that hears the RosterReport of a vehicle the assignment does not
//    name keeps forwarding it to the GCS (msg::RosterRelay, every relay_period_s) until a revision of
//    the assignment names it (the GCS then adds it to a team, AddLateVehicle);
//  - a vehicle holding an assignment that names a vehicle still sending RosterReports (so it has not
//    got it) sends it the assignment, at most every relay_period_s.
// Only what the vehicle heard goes in.

#include <string>

#include "caric/caric_messages.h"
#include "caric/caric_vehicle_state.h"
#include "sim/planner.h"

namespace si::caric {

// A RosterReport heard from `from`.
void OnRosterReportHeard(CaricVehicle& v, const std::string& from, const msg::RosterReport& report,
                         sim::PlannerOutput& out);
// Keeps the newest revision heard (for relaying) and acknowledges it to the sender and the GCS.
void OnAssignmentHeard(CaricVehicle& v, const std::string& from, const TaskAssignment& assignment,
                       sim::PlannerOutput& out);
// Forwards the reports of the vehicles heard and not yet named to the GCS, every relay_period_s.
void RelayReports(CaricVehicle& v, sim::PlannerOutput& out);

}  // namespace si::caric
