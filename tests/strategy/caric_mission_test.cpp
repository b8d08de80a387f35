// One mission of the `caric` strategy: towers, 1E1P, 400 s. The floor is what was measured when the
// test was written (score 326.1 at `swarm-inspect run --scenario towers --fleet 1E1P --strategy caric
// --time-limit 400`), rounded down: a regression guard, not a quality target.

#include <gtest/gtest.h>

#include "planners/registry.h"
#include "scenario/builtin/builtin.h"
#include "sim/mission.h"

namespace si {
namespace {

constexpr double kScoreFloor = 300.0;

TEST(CaricMission, Towers1E1PFliesWithoutCollisions) {
  auto spec = MakeBuiltinScenario("towers");
  ASSERT_TRUE(spec.ok()) << spec.error().message;
  auto scenario = Scenario::Build(*spec);
  ASSERT_TRUE(scenario.ok()) << scenario.error().message;
  auto factory = planners::MakePlannerFactory("caric", std::nullopt);
  ASSERT_TRUE(factory.ok()) << factory.error().message;
  sim::MissionConfig config;
  config.strategy = "caric";
  config.fleet = sim::FleetSize{1, 1};
  config.time_limit_s = 400.0;
  auto result = sim::RunMission(**scenario, config, *factory);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(result->collisions.empty());
  EXPECT_EQ(result->vehicles_alive, 2u);
  for (const auto& v : result->vehicles) EXPECT_TRUE(v.planner_error.empty()) << v.name << ": " << v.planner_error;
  EXPECT_GE(result->score, kScoreFloor);
}

}  // namespace
}  // namespace si
