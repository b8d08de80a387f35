#include "strategy_commands.h"

#include <fmt/format.h>

#include <iostream>
#include <string>

#include "exit_codes.h"
#include "sim/model.h"
#include "strategies/registry.h"

namespace si::cli {

void AddStrategyCommands(CLI::App& app, std::function<int()>& action) {
  CLI::App* strategy = app.add_subcommand("strategy", "the strategies a mission can fly");
  strategy->require_subcommand(1);
  CLI::App* list = strategy->add_subcommand("list", "every strategy: what it does, what it needs, its config file");
  list->callback([&action] {
    action = [] {
      for (const strategies::StrategyRow& row : strategies::Strategies()) {
        const strategies::StrategyNeeds needs = row.needs();
        std::string setup;
        if (needs.depth_camera) setup += fmt::format("depth camera {:g} m", needs.depth_camera->max_range_m);
        if (needs.comm) setup += (setup.empty() ? "" : ", ") + std::string("comm ") + sim::CommModeName(*needs.comm);
        std::cout << fmt::format("{:<16} {}\n", row.name, row.summary);
        if (!setup.empty()) std::cout << fmt::format("{:<16}   needs: {}\n", "", setup);
        if (row.config_file != nullptr)
          std::cout << fmt::format("{:<16}   --strategy-config: {}\n", "", row.config_file);
      }
      return kExitOk;
    };
  });
}

}  // namespace si::cli
