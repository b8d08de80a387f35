#pragma once
// `swarm-inspect strategy list`: the strategy table (strategies/registry.h).

#include <CLI/CLI.hpp>
#include <functional>

namespace si::cli {

void AddStrategyCommands(CLI::App& app, std::function<int()>& action);

}  // namespace si::cli
