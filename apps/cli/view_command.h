#pragma once
// `swarm-inspect view RUN_DIR [--port P]`: serves the built web viewer and one run on 127.0.0.1.

#include <CLI/CLI.hpp>
#include <functional>

namespace si::cli {

void AddViewCommand(CLI::App& app, std::function<int()>& action);

}  // namespace si::cli
