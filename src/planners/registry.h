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

// The factory making every node's planner for `strategy`. `config_file`: the strategy's own YAML
// (for `waypoints`, the waypoint file); errors name the strategy or the file.
Expected<sim::PlannerFactory> MakePlannerFactory(const std::string& strategy,
                                                 const std::optional<std::filesystem::path>& config_file);

}  // namespace si::planners
