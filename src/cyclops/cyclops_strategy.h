#pragma once
// `cyclops` as the strategy table (strategies/registry.h) makes it: the GCS planner and one vehicle planner
// per explorer or photographer, from the defaults or a `--strategy-config` YAML file (cyclops_config.h).

#include <filesystem>
#include <optional>

#include "core/error.h"
#include "sim/planner.h"

namespace si::cyclops {

Expected<sim::PlannerFactory> MakeCyclopsFactory(const std::optional<std::filesystem::path>& config_file);

}  // namespace si::cyclops
