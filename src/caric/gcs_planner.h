#pragma once
// The `caric` GCS (docs/caric-rules.md §16.1-§16.2): collects the vehicles' RosterReports, and when
// the roster is complete (no new vehicle for the timeout, or every roster entry reported) assigns
// teams and task areas and broadcasts the TaskAssignment until every vehicle acknowledged it. Then
// it only collects captures (the simulator does that).
//
// A vehicle heard only after the assignment was made (its report came late, directly or relayed by
// another vehicle as a msg::RosterRelay) joins a team (AddLateVehicle), and the assignment goes out
// again with the next revision until every vehicle acknowledged that one (issue 25; the paper and the
// reference assign once and never again).

#include <map>
#include <optional>
#include <string>

#include "caric/caric_config.h"
#include "caric/caric_messages.h"
#include "caric/task_area.h"
#include "sim/planner.h"

namespace si::caric {

// The assignment as it goes on the wire, computed from the roster the GCS has heard.
TaskAssignment MakeTaskAssignment(const std::vector<RosterVehicle>& roster, const std::vector<OrientedBox>& boxes,
                                  const Vec3& gcs_position_m, const TaskAreaConfig& config);

// Adds `name`, heard after `assignment` was made, and raises its revision: a photographer joins the
// team with the fewest photographers per box volume (ties: the first such team; teams without boxes
// only when no team has any); an explorer gets a team of its own without boxes (it flies home). A name
// already in the assignment changes nothing (false).
bool AddLateVehicle(TaskAssignment& assignment, const std::string& name, Role role);

class GcsPlanner final : public sim::Planner {
 public:
  explicit GcsPlanner(const CaricConfig& config) : config_(config) {}
  sim::PlannerOutput Tick(const sim::Observation& observation) override;

  [[nodiscard]] const std::optional<TaskAssignment>& assignment() const { return assignment_; }

 private:
  void Hear(const std::string& name, const msg::RosterReport& report, double time_s);
  [[nodiscard]] bool RosterComplete(const sim::Observation& obs) const;
  void Assign(const sim::Observation& obs);

  CaricConfig config_;
  std::map<std::string, msg::RosterReport> reports_;  // by vehicle name
  double last_new_report_s_ = 0.0;
  std::optional<TaskAssignment> assignment_;
  std::map<std::string, std::uint32_t> acknowledged_;  // by vehicle: the revision it acknowledged
  double last_broadcast_s_ = -1e9;
};

}  // namespace si::caric
