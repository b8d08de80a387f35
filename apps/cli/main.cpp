// swarm-inspect: the command-line front end. The library never parses argv; this file does, maps
// bad input to one readable line and exit code 2, and leaves all work to the library.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <functional>
#include <iostream>

#include "bench_command.h"
#include "compare_command.h"
#include "exit_codes.h"
#include "replay_command.h"
#include "ros_command.h"
#include "run_command.h"
#include "scenario_commands.h"
#include "score_view_command.h"
#include "strategy_commands.h"
#include "view_command.h"

int main(int argc, char** argv) {
  using namespace si::cli;
  CLI::App app{"swarm-inspect: cooperative aerial inspection with heterogeneous drone teams"};
  app.name("swarm-inspect");
  app.require_subcommand(1);
  app.set_version_flag("--version", "swarm-inspect 0.1.0");
  std::function<int()> action;
  AddRunCommand(app, action);
  AddScenarioCommands(app, action);
  AddStrategyCommands(app, action);
  AddScoreViewCommand(app, action);
  AddViewCommand(app, action);
  AddReplayCommand(app, action);
  AddCompareCommand(app, action);
  AddBenchCommand(app, action);
  AddRosCommand(app, action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "swarm-inspect: " << e.what() << " (see swarm-inspect --help)\n";
    return kExitBadInput;
  }
  try {
    return action ? action() : kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "swarm-inspect: internal error: " << e.what() << "\n";
    return kExitInternalError;
  }
}
