#pragma once

#include <functional>

namespace CLI {
class App;
}

namespace si::cli {

// `bench --suite NAME|FILE [--jobs N] [--out DIR] [--seeds K] [--caric DIR] [--emit slurm|parallel]` and
// `bench collect DIR`.
void AddBenchCommand(CLI::App& app, std::function<int()>& action);

}  // namespace si::cli
