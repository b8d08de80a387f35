#pragma once
// `swarm-inspect scenario list | info | export`.

#include <CLI/CLI.hpp>
#include <functional>

namespace si::cli {

// Registers the `scenario` command and its sub-commands on `app`. `run` receives the action to execute
// after parsing; it returns the process exit code.
void AddScenarioCommands(CLI::App& app, std::function<int()>& action);

}  // namespace si::cli
