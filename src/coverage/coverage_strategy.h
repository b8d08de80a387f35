#pragma once
// The `coverage` strategy as the strategy table (strategies/registry.h) makes it: a beaconing GCS and one
// CoveragePlanner per vehicle, from the defaults or the strategy's YAML file.

#include <filesystem>
#include <optional>

#include "core/error.h"
#include "sim/planner.h"

namespace si::coverage {

// `config_file` replaces the defaults (strict YAML, coverage_config.h); errors name the file and field.
Expected<sim::PlannerFactory> MakeCoverageFactory(const std::optional<std::filesystem::path>& config_file);

}  // namespace si::coverage
