#pragma once
// The `caric` strategy as the strategy table (strategies/registry.h) makes it: the GCS planner and one
// CaricVehiclePlanner per vehicle, from `defaults` or the strategy's YAML file.

#include <filesystem>
#include <optional>

#include "caric/caric_config.h"
#include "core/error.h"
#include "sim/planner.h"

namespace si::caric {

// `config_file` replaces `defaults` (strict YAML, caric_config.h); errors name the file and the field.
Expected<sim::PlannerFactory> MakeCaricFactory(const CaricConfig& defaults,
                                               const std::optional<std::filesystem::path>& config_file);

}  // namespace si::caric
