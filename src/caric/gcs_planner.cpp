#include "caric/gcs_planner.h"

#include <algorithm>

#include "caric/caric_protocol.h"

namespace si::caric {
namespace {

double BoxVolume(const TaskArea& area) {
  double volume = 0.0;
  for (const TaskBox& b : area.boxes) volume += b.box.size_m.prod();
  return volume;
}

}  // namespace

TaskAssignment MakeTaskAssignment(const std::vector<RosterVehicle>& roster, const std::vector<OrientedBox>& boxes,
                                  const Vec3& gcs_position_m, const TaskAreaConfig& config) {
  const TeamAssignment teams = AssignTeams(roster);
  return AssignTaskAreas(boxes, teams.teams, PathStartPoint(config, gcs_position_m, roster), config);
}

bool AddLateVehicle(TaskAssignment& assignment, const std::string& name, Role role) {
  if (AssignmentNames(assignment, name)) return false;
  if (role == Role::kExplorer) {
    assignment.areas.push_back(TaskArea{Team{name, {}}, {}});
  } else {
    if (assignment.areas.empty()) return false;  // no explorer: nobody to map for it
    // Fewest photographers per box volume: p_a / V_a < p_b / V_b, compared as p_a V_b < p_b V_a.
    std::optional<std::size_t> best;
    for (std::size_t t = 0; t < assignment.areas.size(); ++t) {
      const TaskArea& area = assignment.areas[t];
      if (area.boxes.empty()) continue;
      if (!best) {
        best = t;
        continue;
      }
      const TaskArea& b = assignment.areas[*best];
      if (static_cast<double>(area.team.photographers.size()) * BoxVolume(b) <
          static_cast<double>(b.team.photographers.size()) * BoxVolume(area))
        best = t;
    }
    assignment.areas[best.value_or(0)].team.photographers.push_back(name);
  }
  ++assignment.revision;
  return true;
}

void GcsPlanner::Hear(const std::string& name, const msg::RosterReport& report, double time_s) {
  if (!reports_.contains(name)) last_new_report_s_ = time_s;
  reports_[name] = report;
  if (assignment_ && !AssignmentNames(*assignment_, name)) {
    AddLateVehicle(*assignment_, name, report.role == 2 ? Role::kPhotographer : Role::kExplorer);
    last_broadcast_s_ = -1e9;  // the new revision goes out at once
  }
}

bool GcsPlanner::RosterComplete(const sim::Observation& obs) const {
  bool complete = !reports_.empty() && obs.time_s - last_new_report_s_ >= config_.roster_timeout_s;
  if (config_.roster_complete_when_all_reported && obs.roster != nullptr && !reports_.empty()) {
    bool all = true;
    for (const auto& entry : *obs.roster) {
      if (entry.role != sim::NodeRole::kGcs && !reports_.contains(entry.name)) all = false;
    }
    complete = complete || all;
  }
  return complete;
}

void GcsPlanner::Assign(const sim::Observation& obs) {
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
  assignment_ =
      MakeTaskAssignment(roster, obs.boxes != nullptr ? *obs.boxes : no_boxes, obs.state.position_m, config_.task_area);
}

sim::PlannerOutput GcsPlanner::Tick(const sim::Observation& obs) {
  sim::PlannerOutput out;
  for (const sim::Message& m : obs.inbox) {
    if (const auto* report = m.payload.As<msg::RosterReport>()) {
      Hear(m.from, *report, obs.time_s);
    } else if (const auto* relay = m.payload.As<msg::RosterRelay>()) {
      Hear(relay->name, relay->report, obs.time_s);
    } else if (const auto* flag = m.payload.As<msg::StatusFlag>()) {
      if (flag->code == kFlagAssignmentAck) {
        std::uint32_t& revision = acknowledged_[m.from];
        revision = std::max(revision, static_cast<std::uint32_t>(flag->value));
      }
    }
  }
  if (!assignment_) {
    if (!RosterComplete(obs)) return out;
    Assign(obs);
  }
  bool all_acknowledged = true;
  for (const auto& [name, report] : reports_) {
    const auto it = acknowledged_.find(name);
    if (it == acknowledged_.end() || it->second < assignment_->revision) all_acknowledged = false;
  }
  if (!all_acknowledged && obs.time_s - last_broadcast_s_ >= config_.assignment_repeat_period_s) {
    last_broadcast_s_ = obs.time_s;
    out.outbox.push_back(sim::Message{"", sim::kBroadcast, *assignment_});
  }
  return out;
}

}  // namespace si::caric
