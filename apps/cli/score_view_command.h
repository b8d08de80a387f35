#pragma once
// `swarm-inspect score-view`: what one capture from a given state would score.

#include <CLI/CLI.hpp>
#include <functional>

namespace si::cli {

void AddScoreViewCommand(CLI::App& app, std::function<int()>& action);

}  // namespace si::cli
