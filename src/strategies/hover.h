#pragma once
// `hover`: every UAV climbs straight up to a fixed height above its spawn and holds there, camera level.
// The GCS does nothing. The simplest planner that flies, for tests of the simulator.

#include <filesystem>
#include <optional>

#include "core/error.h"
#include "sim/planner.h"

namespace si::strategies {

struct HoverConfig {
  double height_above_spawn_m = 3.0;
};

class HoverPlanner final : public sim::Planner {
 public:
  explicit HoverPlanner(const HoverConfig& config = {}) : config_(config) {}
  sim::PlannerOutput Tick(const sim::Observation& observation) override;

 private:
  HoverConfig config_;
  bool has_target_ = false;
  Vec3 target_m_ = Vec3::Zero();
  double yaw_rad_ = 0.0;
};

using sim::IdlePlanner;

// The `hover` strategy: every vehicle hovers, the GCS idles. It takes no config file (the table refuses
// one before this is called).
Expected<sim::PlannerFactory> MakeHoverFactory(const std::optional<std::filesystem::path>& config_file);

}  // namespace si::strategies
