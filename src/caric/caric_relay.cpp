#include "caric/caric_relay.h"

#include <algorithm>
#include <cstdint>

#include "caric/caric_protocol.h"

namespace si::caric {

void OnRosterReportHeard(CaricVehicle& v, const std::string& from, const msg::RosterReport& report,
                         sim::PlannerOutput& out) {
  v.starts[from] = report.start_m;
  if (!v.latest_assignment) return;
  if (!AssignmentNames(*v.latest_assignment, from)) {
    v.unnamed_heard[from] = report;
    return;
  }
  // Named, and still reporting: it has not got the assignment.
  if (v.now_s - v.last_assignment_forward_s < v.config.relay_period_s) return;
  v.last_assignment_forward_s = v.now_s;
  out.outbox.push_back(sim::Message{"", from, *v.latest_assignment});
}

void OnAssignmentHeard(CaricVehicle& v, const std::string& from, const TaskAssignment& assignment,
                       sim::PlannerOutput& out) {
  const msg::StatusFlag ack{kFlagAssignmentAck, static_cast<std::int64_t>(assignment.revision)};
  out.outbox.push_back(sim::Message{"", from, ack});
  if (!v.gcs_name.empty() && from != v.gcs_name) out.outbox.push_back(sim::Message{"", v.gcs_name, ack});
  if (!v.latest_assignment || assignment.revision > v.latest_assignment->revision) v.latest_assignment = assignment;
}

void RelayReports(CaricVehicle& v, sim::PlannerOutput& out) {
  if (!v.latest_assignment || v.gcs_name.empty() || v.unnamed_heard.empty()) return;
  if (v.now_s - v.last_relay_s < v.config.relay_period_s) return;
  v.last_relay_s = v.now_s;
  for (auto it = v.unnamed_heard.begin(); it != v.unnamed_heard.end();) {
    if (AssignmentNames(*v.latest_assignment, it->first)) {
      it = v.unnamed_heard.erase(it);
      continue;
    }
    out.outbox.push_back(sim::Message{"", v.gcs_name, msg::RosterRelay{it->first, it->second}});
    ++it;
  }
}

}  // namespace si::caric
