#pragma once
// The one planner factory of the strategies: the config they fly (their defaults, or what their
// `--strategy-config` file says, then validated) and one planner per node by role, a GcsPlanner for the
// GCS and a VehiclePlanner for each explorer and photographer. The strategy table
// (strategies/registry.h) calls each strategy's Make*Factory, which is one call of MakeRoleFactory.

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

#include "core/error.h"
#include "sim/planner.h"

namespace si::sim {

namespace role_factory_detail {

// A planner made with what its constructor takes: (config, name, role), (config, name), (config) or
// nothing (a GCS that needs no config, IdlePlanner).
template <typename P, typename Config>
std::unique_ptr<Planner> MakeNodePlanner(const Config& config, const RosterEntry& node) {
  if constexpr (std::is_constructible_v<P, const Config&, const std::string&, NodeRole>) {
    return std::make_unique<P>(config, node.name, node.role);
  } else if constexpr (std::is_constructible_v<P, const Config&, const std::string&>) {
    return std::make_unique<P>(config, node.name);
  } else if constexpr (std::is_constructible_v<P, const Config&>) {
    return std::make_unique<P>(config);
  } else {
    static_assert(std::is_default_constructible_v<P>,
                  "a planner takes (config, name, role), (config, name), (config) or ()");
    return std::make_unique<P>();
  }
}

}  // namespace role_factory_detail

// The config a strategy flies: `defaults` without a file; with one, what `load(file)` returns (which
// errors name the file and the field); either way `validate(config)` must pass (a member such as
// &Config::Validate or a free function returning Status).
template <typename Config, typename Load, typename Validate>
Expected<Config> ResolveConfig(Config defaults, const std::optional<std::filesystem::path>& config_file, Load&& load,
                               Validate&& validate) {
  if (config_file) {
    Expected<Config> loaded = std::invoke(std::forward<Load>(load), *config_file);
    if (!loaded) return loaded.error();
    defaults = std::move(*loaded);
  }
  if (const Status valid = std::invoke(std::forward<Validate>(validate), std::as_const(defaults)); !valid) {
    return valid.error();
  }
  return defaults;
}

// The factory of a strategy with one GcsPlanner and one VehiclePlanner per vehicle, both made from
// `config` (a copy is kept); an error in `config` (from ResolveConfig) is returned as it is.
template <typename Config, typename GcsPlanner, typename VehiclePlanner>
Expected<PlannerFactory> MakeRoleFactory(Expected<Config> resolved) {
  if (!resolved) return resolved.error();
  return PlannerFactory([config = std::move(*resolved)](const RosterEntry& node) -> Expected<std::unique_ptr<Planner>> {
    if (node.role == NodeRole::kGcs) return role_factory_detail::MakeNodePlanner<GcsPlanner>(config, node);
    return role_factory_detail::MakeNodePlanner<VehiclePlanner>(config, node);
  });
}

}  // namespace si::sim
