#pragma once
// Strategy names -> planner factories. `--strategy NAME [--strategy-config FILE]` resolve here.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "sim/mission.h"

namespace si::planners {

const std::vector<std::string>& StrategyNames();

// What a strategy needs of the mission besides its planners: the peers carry a depth camera, and the
// "+" variants assume unlimited communication. `run` applies these and records them in its config.
struct StrategySetup {
  sim::PlannerFactory factory;
  std::optional<sim::DepthCameraConfig> depth_camera;
  std::optional<sim::CommMode> comm;
};

Expected<StrategySetup> MakeStrategy(const std::string& strategy,
                                     const std::optional<std::filesystem::path>& config_file);

// The factory making every node's planner for `strategy`. `config_file`: the strategy's own YAML
// (for `waypoints`, the waypoint file); errors name the strategy or the file.
Expected<sim::PlannerFactory> MakePlannerFactory(const std::string& strategy,
                                                 const std::optional<std::filesystem::path>& config_file);

}  // namespace si::planners
