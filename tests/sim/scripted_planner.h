#pragma once
// Planners driven by a function of the observation, for the mission tests.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "sim/mission.h"

namespace si::sim::testing {

// A message type of the tests' own: the simulator moves it without knowing it (sim/messages.h).
struct Ping {
  static constexpr const char* kTypeName = "test.ping";
  std::int64_t value = 0;
  [[nodiscard]] std::size_t EncodedSizeBytes() const { return 8; }
};

class ScriptedPlanner final : public Planner {
 public:
  using Fn = std::function<PlannerOutput(const Observation&)>;
  explicit ScriptedPlanner(Fn fn) : fn_(std::move(fn)) {}
  PlannerOutput Tick(const Observation& obs) override { return fn_(obs); }

 private:
  Fn fn_;
};

// Each vehicle gets fn(name) as its planner; the GCS gets `gcs` (or an idle one).
inline PlannerFactory Factory(std::function<ScriptedPlanner::Fn(const std::string&)> vehicle,
                              ScriptedPlanner::Fn gcs = nullptr) {
  return [vehicle, gcs](const RosterEntry& node) -> Expected<std::unique_ptr<Planner>> {
    if (node.role == NodeRole::kGcs) {
      return std::unique_ptr<Planner>(
          std::make_unique<ScriptedPlanner>(gcs ? gcs : [](const Observation&) { return PlannerOutput{}; }));
    }
    return std::unique_ptr<Planner>(std::make_unique<ScriptedPlanner>(vehicle(node.name)));
  };
}

inline PlannerOutput GoTo(const Vec3& p, double gimbal_yaw = 0.0) {
  PlannerOutput out;
  Setpoint s;
  s.position_m = p;
  out.setpoint = s;
  out.gimbal = GimbalCommand{GimbalCommand::Mode::kAngle, 0.0, gimbal_yaw};
  return out;
}

}  // namespace si::sim::testing
