#pragma once
// A whole mission in a test: a strategy flown on a built-in scenario (or random:<seed>), one worker
// thread, failing the test (not crashing) when anything on the way does not build.

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>

#include "scenario/builtin/builtin.h"
#include "sim/mission.h"
#include "strategies/registry.h"
#include "test_util.h"

namespace si::testing {

// `config_yaml`: the text of a --strategy-config file (empty: the strategy's defaults).
inline sim::MissionResult FlyBuiltin(const std::string& strategy, const std::string& site, sim::FleetSize fleet,
                                     double time_limit_s, const std::string& config_yaml = "") {
  auto spec = MakeBuiltinScenario(site);
  EXPECT_TRUE(spec.ok()) << site;
  if (!spec.ok()) return {};
  auto scenario = Scenario::Build(*spec);
  EXPECT_TRUE(scenario.ok()) << site;
  if (!scenario.ok()) return {};
  TempDir dir;
  std::optional<std::filesystem::path> file;
  if (!config_yaml.empty()) file = dir.Write(strategy + ".yaml", config_yaml);
  auto setup = strategies::MakeStrategy(strategy, file);
  EXPECT_TRUE(setup.ok()) << setup.error().message;
  if (!setup.ok()) return {};
  sim::MissionConfig config;
  config.strategy = strategy;
  config.fleet = fleet;
  config.time_limit_s = time_limit_s;
  config.threads = 1;
  auto result = sim::RunMission(**scenario, config, setup->factory);
  EXPECT_TRUE(result.ok()) << result.error().message;
  return result.ok() ? *result : sim::MissionResult{};
}

}  // namespace si::testing
