// The strategy table: every row makes planners for every role, and its errors name what is wrong.

#include "strategies/registry.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "test_util.h"

namespace si::strategies {
namespace {

TEST(StrategyTable, NamesAreUniqueAndFoundInTableOrder) {
  std::set<std::string> seen;
  for (const StrategyRow& row : Strategies()) {
    EXPECT_TRUE(seen.insert(row.name).second) << row.name;
    EXPECT_EQ(FindStrategy(row.name), &row);
    EXPECT_GT(std::string(row.summary).size(), 10u) << row.name;
  }
  EXPECT_EQ(StrategyNames().size(), Strategies().size());
  EXPECT_EQ(StrategyNames().front(), Strategies().front().name);
  EXPECT_EQ(FindStrategy("nope"), nullptr);
}

TEST(StrategyTable, EveryRowButTheDemosInspects) {
  for (const StrategyRow& row : Strategies()) {
    const std::string name = row.name;
    EXPECT_EQ(row.inspects, name != "waypoints" && name != "hover") << name;
    // A row that flies as another one flies as a row of the table that inspects as it does.
    if (row.same_flight_as != nullptr) {
      const StrategyRow* base = FindStrategy(row.same_flight_as);
      ASSERT_NE(base, nullptr) << name;
      EXPECT_EQ(base->same_flight_as, nullptr) << name;
      EXPECT_EQ(base->inspects, row.inspects) << name;
    }
  }
}

TEST(StrategyTable, EveryRowMakesAPlannerForEveryRole) {
  const sim::RosterEntry nodes[] = {
      {"gcs", sim::NodeRole::kGcs}, {"e1", sim::NodeRole::kExplorer}, {"p1", sim::NodeRole::kPhotographer}};
  for (const StrategyRow& row : Strategies()) {
    SCOPED_TRACE(row.name);
    auto setup = MakeStrategy(row.name, std::nullopt);
    ASSERT_TRUE(setup.ok()) << setup.error().message;
    for (const auto& node : nodes) {
      auto planner = setup->factory(node);
      ASSERT_TRUE(planner.ok()) << planner.error().message;
      ASSERT_NE(*planner, nullptr);
      EXPECT_GT((*planner)->TickPeriod_s(), 0.0);
    }
    const StrategyNeeds needs = row.needs();
    EXPECT_EQ(setup->depth_camera.has_value(), needs.depth_camera.has_value());
    EXPECT_EQ(setup->comm.has_value(), needs.comm.has_value());
    // A strategy that needs a depth camera cannot be made without its sensors.
    EXPECT_EQ(MakePlannerFactory(row.name, std::nullopt).ok(), !needs.depth_camera.has_value());
  }
}

TEST(StrategyTable, ErrorsNameTheStrategyOrTheFile) {
  auto unknown = MakeStrategy("nope", std::nullopt);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("unknown strategy 'nope'"), std::string::npos);
  EXPECT_NE(unknown.error().message.find("caric-reference"), std::string::npos);  // lists the known ones

  testing::TempDir dir;
  const auto file = dir.Write("config.yaml", "bogus_key: 1\n");
  for (const StrategyRow& row : Strategies()) {
    SCOPED_TRACE(row.name);
    auto made = MakeStrategy(row.name, file);
    ASSERT_FALSE(made.ok());  // no strategy takes an unknown key; the others take no file at all
    if (row.config_file == nullptr) {
      EXPECT_NE(made.error().message.find("takes no --strategy-config"), std::string::npos);
    } else {
      EXPECT_NE(made.error().message.find("config.yaml"), std::string::npos) << made.error().message;
    }
  }
}

}  // namespace
}  // namespace si::strategies
