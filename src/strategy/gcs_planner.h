#pragma once
// The `caric` GCS (seed-strategy.md sections 1-2): collects the vehicles' RosterReports, and when the
// roster is complete (no new vehicle for the timeout, or every roster entry reported) assigns teams and
// task areas and broadcasts the TaskAssignment until every vehicle acknowledged it. Then it only
// collects captures (the simulator does that).

#include <map>
#include <optional>
#include <set>
#include <string>

#include "sim/planner.h"
#include "strategy/caric_config.h"
#include "strategy/caric_messages.h"
#include "strategy/task_area.h"

namespace si::strategy {

// The assignment as it goes on the wire, computed from the roster the GCS has heard.
TaskAssignment MakeTaskAssignment(const std::vector<RosterVehicle>& roster, const std::vector<OrientedBox>& boxes,
                                  const Vec3& gcs_position_m, const TaskAreaConfig& config);

class GcsPlanner final : public sim::Planner {
 public:
  explicit GcsPlanner(const CaricConfig& config) : config_(config) {}
  sim::PlannerOutput Tick(const sim::Observation& observation) override;

  [[nodiscard]] const std::optional<TaskAssignment>& assignment() const { return assignment_; }

 private:
  CaricConfig config_;
  std::map<std::string, msg::RosterReport> reports_;  // by vehicle name
  double last_new_report_s_ = 0.0;
  std::optional<TaskAssignment> assignment_;
  std::set<std::string> acknowledged_;
  double last_broadcast_s_ = -1e9;
};

}  // namespace si::strategy
