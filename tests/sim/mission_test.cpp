#include "sim/mission.h"

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>

#include "core/file.h"
#include "scripted_planner.h"
#include "sim/replay.h"
#include "sim/result_json.h"
#include "strategies/registry.h"
#include "test_util.h"
#include "test_worlds.h"

namespace si::sim {
namespace {

std::shared_ptr<const Scenario> Wall() {
  auto built = Scenario::Build(testing::WallSpec());
  EXPECT_TRUE(built.ok()) << built.error().message;
  return *built;
}

using testing::Factory;
using testing::GoTo;
using testing::ScriptedPlanner;

TEST(MissionTest, HoverMissionEndsWithEveryoneAliveAtHeight) {
  auto scenario = Wall();
  auto factory = strategies::MakePlannerFactory("hover", std::nullopt);
  ASSERT_TRUE(factory.ok());
  MissionConfig config;
  config.strategy = "hover";
  auto result = RunMission(*scenario, config, *factory);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_EQ(result->vehicles_alive, 2u);
  EXPECT_TRUE(result->collisions.empty());
  EXPECT_NEAR(result->vehicles[0].final_position_m.z(), 3.1, 0.05);
  EXPECT_NEAR(result->vehicles[0].distance_m, 3.0, 0.2);
  EXPECT_EQ(result->fleet, "1E1P");
  EXPECT_DOUBLE_EQ(result->max_score, 45.0);
  EXPECT_EQ(result->timeline.size(), 21u);  // 0..20 s at 1 Hz
  EXPECT_LT(result->mission_start_s, 1.0);  // the clock starts at take-off
  // Holding 3 m above its spawn: home and still; the wall (x = 10) 10 m away, the other vehicle 3 m.
  EXPECT_TRUE(result->vehicles[0].ended_home);
  EXPECT_TRUE(result->vehicles[0].ended_still);
  EXPECT_LT(result->vehicles[0].final_speed_mps, 0.05);
  EXPECT_DOUBLE_EQ(result->vehicles[0].min_structure_distance_m, kNearMissRange_m);
  EXPECT_NEAR(result->min_separation_m, 3.0, 1e-6);
}

TEST(MissionTest, AVehicleStillFlyingAtTheEndIsNeitherHomeNorStill) {
  auto scenario = Wall();
  auto factory = Factory([](const std::string& name) -> ScriptedPlanner::Fn {
    if (name == "jurong") {  // back and forth along y, 3 m from the wall, never stopping
      return [](const Observation& o) { return GoTo(Vec3(7, o.time_s < 10 ? 8 : -8, 5)); };
    }
    return [](const Observation&) { return GoTo(Vec3(0, 3, 3.1)); };
  });
  MissionConfig config;
  config.time_limit_s = 12;
  auto result = RunMission(*scenario, config, factory);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(result->collisions.empty());
  const VehicleResult& jurong = result->vehicles[0];
  EXPECT_FALSE(jurong.ended_home);
  EXPECT_FALSE(jurong.ended_still);
  EXPECT_GT(jurong.final_speed_mps, 1.0);
  // Its centre at x = 7 once there: 3 m from the wall's face at x = 10 (the ground, 5 m below, is not
  // structure); the photographer, holding above its spawn, more than 10 m from the wall.
  EXPECT_NEAR(jurong.min_structure_distance_m, 3.0, 0.1);
  EXPECT_DOUBLE_EQ(result->vehicles[1].min_structure_distance_m, kNearMissRange_m);
  EXPECT_LT(result->min_separation_m, kNearMissRange_m);
}

TEST(MissionTest, FacingTheWallScoresAndGcsGetsItOverLineOfSight) {
  auto scenario = Wall();
  // Both hover 4 m from the wall at 5 m height looking at it; the GCS at x = 0 sees them directly.
  auto factory = Factory([](const std::string& name) -> ScriptedPlanner::Fn {
    const Vec3 target(6, name == "jurong" ? -2.0 : 2.0, 5);
    return [target](const Observation&) { return GoTo(target); };
  });
  auto result = RunMission(*scenario, MissionConfig{}, factory);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(result->collisions.empty());
  EXPECT_GT(result->score, 10.0);
  EXPECT_GT(result->points_detected, 10u);
  EXPECT_LE(result->score, result->max_score);
  // Everything the vehicles captured reached the GCS (it was in line of sight the whole time).
  const double own = std::max(result->vehicles[0].best_record_sum, result->vehicles[1].best_record_sum);
  EXPECT_GE(result->score + 1e-9, own);
}

TEST(MissionTest, CapturesReachTheGcsOnlyOverLineOfSight) {
  // The GCS stands behind the wall (x = 20), so vehicles photographing the near face cannot upload.
  auto spec = testing::WallSpec();
  spec.gcs_position_m = Vec3(20, 0, 0.1);
  auto scenario = Scenario::Build(spec);
  ASSERT_TRUE(scenario.ok());
  // jurong stays on the ground. changi photographs the near face for 12 s, then climbs to 30 m, from
  // where it sees the GCS over the wall.
  auto factory = Factory([](const std::string& name) -> ScriptedPlanner::Fn {
    if (name != "changi") return [](const Observation&) { return PlannerOutput{}; };
    return [](const Observation& o) { return GoTo(o.mission_time_s < 12.0 ? Vec3(6, 0, 5) : Vec3(6, 0, 30)); };
  });
  auto result = RunMission(**scenario, MissionConfig{}, factory);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(result->collisions.empty());
  const auto& timeline = result->timeline;
  ASSERT_EQ(timeline.size(), 21u);
  EXPECT_EQ(timeline[10].second, 0.0);  // captured plenty by then, uploaded nothing
  EXPECT_GT(result->vehicles[1].best_record_sum, 5.0);
  EXPECT_GT(result->score, 5.0);  // uploaded once over the wall
  EXPECT_NEAR(result->score, result->vehicles[1].best_record_sum, 1e-9);
}

TEST(MissionTest, FlyingIntoTheWallKillsAndIsReported) {
  auto scenario = Wall();
  auto factory = Factory([](const std::string& name) -> ScriptedPlanner::Fn {
    if (name == "jurong") return [](const Observation&) { return GoTo(Vec3(20, 0, 5)); };
    return [](const Observation& o) { return GoTo(o.state.position_m + Vec3(0, 0, 0)); };
  });
  auto result = RunMission(*scenario, MissionConfig{}, factory);
  ASSERT_TRUE(result.ok()) << result.error().message;
  ASSERT_EQ(result->collisions.size(), 1u);
  EXPECT_EQ(result->collisions[0].vehicle, "jurong");
  EXPECT_EQ(result->collisions[0].other, "structure");
  EXPECT_NEAR(result->collisions[0].position_m.x(), 10 - 0.63, 0.1);  // body radius short of the wall
  EXPECT_FALSE(result->vehicles[0].alive);
  EXPECT_NEAR(result->vehicles[0].final_position_m.z(), 0.1, 1e-6);  // fell to the ground
  EXPECT_EQ(result->vehicles_alive, 1u);
}

TEST(MissionTest, TwoVehiclesMeetingBothDie) {
  auto scenario = Wall();
  auto factory = Factory([](const std::string&) -> ScriptedPlanner::Fn {
    return [](const Observation&) { return GoTo(Vec3(0, 1.5, 4)); };
  });
  auto result = RunMission(*scenario, MissionConfig{}, factory);
  ASSERT_TRUE(result.ok()) << result.error().message;
  ASSERT_EQ(result->collisions.size(), 2u);
  EXPECT_EQ(result->vehicles_alive, 0u);
}

TEST(MissionTest, ThrowingPlannerIsIsolatedAndNanSetpointsRejected) {
  auto scenario = Wall();
  auto factory = Factory([](const std::string& name) -> ScriptedPlanner::Fn {
    if (name == "jurong") {
      return [](const Observation& o) -> PlannerOutput {
        if (o.time_s > 2.0) throw std::runtime_error("planner bug");
        return GoTo(Vec3(0, 0, 3));
      };
    }
    return [](const Observation& o) {
      PlannerOutput out = GoTo(Vec3(0, 3, 3));
      if (o.time_s > 1.0) out.setpoint->position_m.x() = std::numeric_limits<double>::quiet_NaN();
      return out;
    };
  });
  auto result = RunMission(*scenario, MissionConfig{}, factory);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_EQ(result->vehicles[0].planner_error, "planner bug");
  EXPECT_TRUE(result->vehicles[0].alive);
  EXPECT_GT(result->vehicles[0].final_position_m.z(), 1.0);  // held in the air
  EXPECT_GT(result->vehicles[1].rejected_setpoints, 100u);
  EXPECT_TRUE(result->vehicles[1].final_position_m.allFinite());
  ASSERT_EQ(result->planner_errors.size(), 1u);
  EXPECT_EQ(result->planner_errors[0].node, "jurong");
  EXPECT_EQ(result->planner_errors[0].what, "planner bug");
  EXPECT_GT(result->planner_errors[0].time_s, 0.0);
  EXPECT_FALSE(result->warnings.empty());  // the rejected setpoints
}

TEST(MissionTest, MessagesNeedLineOfSightUnlessUnlimited) {
  auto scenario = Wall();
  // jurong stays at the spawn side; changi flies round the end of the wall to behind it. jurong
  // broadcasts every tick; count what changi receives in sight (first 3 s) and hidden (after 16 s).
  for (const CommMode mode : {CommMode::kLineOfSight, CommMode::kUnlimited}) {
    auto hidden_received = std::make_shared<int>(0);
    auto visible_received = std::make_shared<int>(0);
    auto factory = Factory([=](const std::string& name) -> ScriptedPlanner::Fn {
      if (name == "jurong") {
        return [](const Observation&) {
          PlannerOutput out = GoTo(Vec3(0, 0, 3));
          out.outbox.push_back(Message{"", kBroadcast, testing::Ping{2}});
          return out;
        };
      }
      return [=](const Observation& o) {
        if (o.mission_time_s < 3.0) *visible_received += static_cast<int>(o.inbox.size());
        if (o.mission_time_s > 16.0) *hidden_received += static_cast<int>(o.inbox.size());
        if (o.mission_time_s < 3.0) return GoTo(Vec3(0, 3, 3));
        if (o.mission_time_s < 8.0) return GoTo(Vec3(5, 14, 3));
        if (o.mission_time_s < 12.0) return GoTo(Vec3(20, 14, 3));
        return GoTo(Vec3(20, 0, 3));
      };
    });
    MissionConfig config;
    config.comm_mode = mode;
    auto result = RunMission(*scenario, config, factory);
    ASSERT_TRUE(result.ok()) << result.error().message;
    EXPECT_TRUE(result->collisions.empty());
    EXPECT_GT(*visible_received, 10);
    if (mode == CommMode::kLineOfSight) {
      EXPECT_EQ(*hidden_received, 0);
    } else {
      EXPECT_GT(*hidden_received, 10);
    }
    EXPECT_GT(result->vehicles[0].comm_bytes_sent, 0u);
    EXPECT_EQ(result->comm_bytes, result->vehicles[0].comm_bytes_sent);
  }
}

TEST(MissionTest, SpawnInsideTheStructureIsAnError) {
  auto spec = testing::WallSpec();
  spec.vehicles[0].position_m = Vec3(10.5, 0, 5);
  auto scenario = Scenario::Build(spec);
  ASSERT_TRUE(scenario.ok());
  auto factory = strategies::MakePlannerFactory("hover", std::nullopt);
  auto result = RunMission(**scenario, MissionConfig{}, *factory);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().message.find("'jurong' spawns inside the structure"), std::string::npos);
}

// Same inputs -> bit-identical result (minus wall time) and replay, with 1 and 2 threads.
TEST(MissionTest, DeterministicAcrossRunsAndThreadCounts) {
  auto scenario = Wall();
  auto factory = strategies::MakePlannerFactory("waypoints", std::nullopt);
  ASSERT_TRUE(factory.ok());
  si::testing::TempDir dir;
  std::vector<std::string> results;
  std::vector<std::string> replays;
  for (int threads : {1, 2, 1}) {
    MissionConfig config;
    config.threads = threads;
    config.time_limit_s = 30;
    const auto path = dir / ("run" + std::to_string(results.size()) + ".replay");
    auto writer = ReplayWriter::Open(path, "{}", *scenario);
    ASSERT_TRUE(writer.ok());
    auto result = RunMission(*scenario, config, *factory, {}, writer->get());
    ASSERT_TRUE(result.ok()) << result.error().message;
    ASSERT_TRUE((*writer)->Close().ok());
    results.push_back(ResultToJson(*result, "", false));
    auto bytes = ReadFile(path);
    ASSERT_TRUE(bytes.ok());
    replays.push_back(*bytes);
  }
  EXPECT_EQ(results[0], results[1]);
  EXPECT_EQ(results[0], results[2]);
  EXPECT_EQ(replays[0], replays[1]);
  EXPECT_EQ(replays[0], replays[2]);
  EXPECT_GT(replays[0].size(), 1000u);
}

TEST(MissionTest, EveryPlannerGetsItsOwnSeedFromTheMissionSeed) {
  auto scenario = Wall();
  const auto seeds_of = [&](std::uint64_t mission_seed) {
    auto seen = std::make_shared<std::map<std::string, std::uint64_t>>();
    auto record = [seen](const std::string& name) {
      return [seen, name](const Observation& o) {
        (*seen)[name] = o.seed;
        return PlannerOutput{};
      };
    };
    MissionConfig config;
    config.seed = mission_seed;
    config.time_limit_s = 1.0;
    config.max_wait_for_takeoff_s = 0.5;
    auto result = RunMission(*scenario, config, Factory(record, record("gcs")));
    EXPECT_TRUE(result.ok());
    return *seen;
  };
  const auto a = seeds_of(7);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a.at("gcs"), NodeSeed(7, 0));
  EXPECT_EQ(a.at("jurong"), NodeSeed(7, 1));
  EXPECT_EQ(a.at("changi"), NodeSeed(7, 2));
  EXPECT_NE(a.at("jurong"), a.at("changi"));
  EXPECT_EQ(seeds_of(7), a);
  EXPECT_NE(seeds_of(8).at("jurong"), a.at("jurong"));
  // Pinned, so that a seed gives the same streams on every machine and build.
  EXPECT_EQ(NodeSeed(0, 0), 0xe220a8397b1dcdafull);
}

}  // namespace
}  // namespace si::sim
