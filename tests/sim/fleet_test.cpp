#include "sim/fleet.h"

#include <gtest/gtest.h>

#include "test_worlds.h"

namespace si::sim {
namespace {

TEST(FleetTest, ParseAndName) {
  auto fleet = ParseFleet("2E3P");
  ASSERT_TRUE(fleet.ok());
  EXPECT_EQ(fleet->explorers, 2);
  EXPECT_EQ(fleet->photographers, 3);
  EXPECT_EQ(FleetName(*fleet), "2E3P");
  for (const char* bad : {"", "2e3p", "E3P", "2E", "0E0P", "99E1P", "2E3P ", "-1E2P"}) {
    EXPECT_FALSE(ParseFleet(bad).ok()) << bad;
  }
}

TEST(FleetTest, TakesScenarioSpawnsThenGeneratesNearTheGcs) {
  auto scenario = Scenario::Build(testing::WallSpec());
  ASSERT_TRUE(scenario.ok());
  const auto one = SelectFleet(**scenario, FleetSize{1, 0});
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].name, "jurong");
  const auto many = SelectFleet(**scenario, FleetSize{2, 2});
  ASSERT_EQ(many.size(), 4u);
  EXPECT_EQ(many[0].name, "jurong");
  EXPECT_EQ(many[1].name, "explorer2");
  EXPECT_EQ(many[1].role, Role::kExplorer);
  EXPECT_EQ(many[2].name, "changi");
  EXPECT_EQ(many[3].name, "photographer4");
  EXPECT_DOUBLE_EQ(many[3].position_m.z(), 0.1);
  EXPECT_GT((many[1].position_m - many[3].position_m).norm(), 2.0);
  EXPECT_EQ(FleetName(FleetOf(**scenario)), "1E1P");
}

}  // namespace
}  // namespace si::sim
