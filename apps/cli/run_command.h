#pragma once
// `swarm-inspect run`: one mission, with a progress bar, a summary table or JSON, and files under --out.

#include <CLI/CLI.hpp>
#include <functional>

namespace si::cli {

void AddRunCommand(CLI::App& app, std::function<int()>& action);

}  // namespace si::cli
