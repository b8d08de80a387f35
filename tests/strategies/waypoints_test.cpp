#include "strategies/waypoints.h"

#include <gtest/gtest.h>

#include "scenario/load.h"
#include "sim/mission.h"
#include "sim/result_json.h"
#include "strategies/registry.h"
#include "test_util.h"

namespace si::strategies {
namespace {

TEST(WaypointPlanTest, LoadsAFileAndRejectsBadOnes) {
  testing::TempDir dir;
  auto plan = LoadWaypointPlan(dir.Write("plan.yaml", R"(cruise_speed_mps: 3
vehicles:
  jurong:
    - {position_m: [0, 5, 10], yaw_deg: 90, gimbal_pitch_deg: 10, hold_s: 2}
    - {position_m: [10, 5, 10]}
  changi: []
)"));
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  EXPECT_DOUBLE_EQ(plan->cruise_speed_mps, 3.0);
  ASSERT_EQ(plan->vehicles.at("jurong").size(), 2u);
  EXPECT_NEAR(plan->vehicles.at("jurong")[0].yaw_rad, kPi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(plan->vehicles.at("jurong")[0].hold_s, 2.0);
  EXPECT_TRUE(plan->vehicles.at("changi").empty());

  auto unknown =
      LoadWaypointPlan(dir.Write("u.yaml", "vehicles:\n  jurong:\n    - {position_m: [0, 0, 1], speed: 2}\n"));
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("line 3: unknown key 'vehicles.jurong[0].speed'"), std::string::npos)
      << unknown.error().message;
  auto short_list = LoadWaypointPlan(dir.Write("s.yaml", "vehicles:\n  jurong:\n    - {position_m: [0, 0]}\n"));
  ASSERT_FALSE(short_list.ok());
  EXPECT_NE(short_list.error().message.find("expected a list of 3 numbers"), std::string::npos);
  auto negative = LoadWaypointPlan(dir.Write("n.yaml", "cruise_speed_mps: -1\nvehicles: {}\n"));
  ASSERT_FALSE(negative.ok());
  auto missing = LoadWaypointPlan(dir / "none.yaml");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("file not found"), std::string::npos);
}

TEST(WaypointPlanTest, BoxPlanStaysOutsideTheBoxesFootprint) {
  OrientedBox box;
  box.center_m = Vec3(50, 50, 20);
  box.size_m = Vec3(20, 10, 40);
  box.R_world_box = RotationZ(DegToRad(30));
  WaypointsConfig config;
  const auto plan = WaypointsPlanner::PlanFromBoxes({box}, 0, 2, Vec3(0, 0, 0.1), config);
  ASSERT_FALSE(plan.empty());
  for (const auto& w : plan) {
    // Every waypoint is at least the stand-off outside the box in the box's own frame, except the
    // climb above the spawn (which is far away anyway).
    const Vec3 local = box.ToBox(w.position_m).cwiseAbs();
    const bool outside_xy = local.x() > box.size_m.x() / 2 + 1.0 || local.y() > box.size_m.y() / 2 + 1.0;
    EXPECT_TRUE(outside_xy) << w.position_m.transpose();
  }
  // Vehicle 0 of 2 flies layers 0, 2, 4, ...: heights 3, 15, 27, 39 m (step 6 m, top 40 m).
  std::vector<double> heights;
  for (const auto& w : plan) {
    if (heights.empty() || heights.back() != w.position_m.z()) heights.push_back(w.position_m.z());
  }
  EXPECT_EQ(heights, (std::vector<double>{3, 15, 27, 39}));
}

TEST(WaypointsMissionTest, ScriptedVehicleReachesItsWaypointsAndOthersHover) {
  testing::TempDir dir;
  const auto file = dir.Write("plan.yaml", R"(vehicles:
  jurong:
    - {position_m: [0, 0, 6]}
    - {position_m: [-8, 0, 6], hold_s: 1}
)");
  auto scenario = LoadScenario("hangar", std::nullopt);
  ASSERT_TRUE(scenario.ok());
  // hangar's explorer is jurong at (-11, 11): the first waypoint is 14 m away.
  auto factory = MakePlannerFactory("waypoints", file);
  ASSERT_TRUE(factory.ok()) << factory.error().message;
  sim::MissionConfig config;
  config.time_limit_s = 40;
  auto result = sim::RunMission(**scenario, config, *factory);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(result->collisions.empty());
  EXPECT_LT((result->vehicles[0].final_position_m - Vec3(-8, 0, 6)).norm(), 0.3);
  // Unlisted vehicles hover 3 m above their spawn.
  EXPECT_NEAR(result->vehicles[1].final_position_m.z(), 3.1, 0.1);
}

TEST(WaypointsMissionTest, TowersRunIsIdenticalOnOneAndTwoThreads) {
  auto scenario = LoadScenario("towers", std::nullopt);
  ASSERT_TRUE(scenario.ok());
  auto factory = MakePlannerFactory("waypoints", std::nullopt);
  std::vector<std::string> results;
  for (int threads : {1, 2}) {
    sim::MissionConfig config;
    config.fleet = sim::FleetSize{2, 3};
    config.time_limit_s = 60;
    config.threads = threads;
    auto result = sim::RunMission(**scenario, config, *factory);
    ASSERT_TRUE(result.ok()) << result.error().message;
    EXPECT_TRUE(result->collisions.empty());
    EXPECT_GT(result->score, 0.0);
    results.push_back(sim::ResultToJson(*result, "", false));
  }
  EXPECT_EQ(results[0], results[1]);
}

TEST(RegistryTest, UnknownStrategyListsTheKnownOnes) {
  auto factory = MakePlannerFactory("teleport", std::nullopt);
  ASSERT_FALSE(factory.ok());
  EXPECT_NE(factory.error().message.find("waypoints, hover"), std::string::npos);
}

}  // namespace
}  // namespace si::strategies
