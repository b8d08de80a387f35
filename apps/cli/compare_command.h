#pragma once
// `swarm-inspect compare RUN_A RUN_B [--out DIR]`: two run folders of one scenario side by side, as text
// on stdout and, with --out, DIR/compare.html (docs/compare.md).

#include <functional>

namespace CLI {
class App;
}

namespace si::cli {

void AddCompareCommand(CLI::App& app, std::function<int()>& action);

}  // namespace si::cli
