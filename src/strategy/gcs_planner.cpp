#include "strategy/gcs_planner.h"

#include "strategy/caric_protocol.h"

namespace si::strategy {

TaskAssignment MakeTaskAssignment(const std::vector<RosterVehicle>& roster, const std::vector<OrientedBox>& boxes,
                                  const Vec3& gcs_position_m, const TaskAreaConfig& config) {
  const TeamAssignment teams = AssignTeams(roster);
  return AssignTaskAreas(boxes, teams.teams, PathStartPoint(config, gcs_position_m, roster), config);
}

sim::PlannerOutput GcsPlanner::Tick(const sim::Observation& obs) {
  sim::PlannerOutput out;
  for (const sim::Message& m : obs.inbox) {
    if (const auto* report = m.payload.As<msg::RosterReport>()) {
      if (!reports_.contains(m.from)) last_new_report_s_ = obs.time_s;
      reports_[m.from] = *report;
    } else if (const auto* flag = m.payload.As<msg::StatusFlag>()) {
      if (flag->code == kFlagAssignmentAck) acknowledged_.insert(m.from);
    }
  }
  if (!assignment_) {
    bool complete = !reports_.empty() && obs.time_s - last_new_report_s_ >= config_.roster_timeout_s;
    if (config_.roster_complete_when_all_reported && obs.roster != nullptr && !reports_.empty()) {
      bool all = true;
      for (const auto& entry : *obs.roster) {
        if (entry.role != sim::NodeRole::kGcs && !reports_.contains(entry.name)) all = false;
      }
      complete = complete || all;
    }
    if (!complete) return out;
    // Roster order (the observation's) when known, else name order.
    std::vector<RosterVehicle> roster;
    const auto add = [&](const std::string& name, const msg::RosterReport& r) {
      roster.push_back(RosterVehicle{name, r.role == 2 ? Role::kPhotographer : Role::kExplorer, r.start_m});
    };
    if (obs.roster != nullptr) {
      for (const auto& entry : *obs.roster) {
        if (const auto it = reports_.find(entry.name); it != reports_.end()) add(entry.name, it->second);
      }
    } else {
      for (const auto& [name, r] : reports_) add(name, r);
    }
    const std::vector<OrientedBox> no_boxes;
    assignment_ = MakeTaskAssignment(roster, obs.boxes != nullptr ? *obs.boxes : no_boxes, obs.state.position_m,
                                     config_.task_area);
  }
  if (acknowledged_.size() < reports_.size() && obs.time_s - last_broadcast_s_ >= config_.assignment_repeat_period_s) {
    last_broadcast_s_ = obs.time_s;
    out.outbox.push_back(sim::Message{"", sim::kBroadcast, *assignment_});
  }
  return out;
}

}  // namespace si::strategy
