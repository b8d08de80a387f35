#pragma once
// `swarm-inspect replay dump RUN_DIR [--vehicle NAME] [--every S]`: a replay as text, to diagnose a
// flight without a browser: per vehicle, each change of its planner's status (mode and target) and of
// alive, with the time and position, and its position every S seconds.

#include <CLI/CLI.hpp>
#include <functional>

namespace si::cli {

void AddReplayCommand(CLI::App& app, std::function<int()>& action);

}  // namespace si::cli
