#include "sim/faults.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "scripted_planner.h"
#include "sim/faults_yaml.h"
#include "sim/mission.h"
#include "test_worlds.h"

namespace si::sim {
namespace {

using testing::Factory;
using testing::GoTo;

const std::vector<std::string> kNodes{"gcs", "jurong", "changi"};

TEST(FaultsTest, ValidationNamesTheFault) {
  FaultSchedule f;
  f.kills.push_back({"nobody", 3.0});
  auto s = ValidateFaults(f, kNodes);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("kill 1"), std::string::npos);
  EXPECT_NE(s.error().message.find("nobody"), std::string::npos);

  f = {};
  f.kills.push_back({"gcs", 3.0});
  EXPECT_FALSE(ValidateFaults(f, kNodes).ok());  // the GCS is not a vehicle

  f = {};
  f.link_cuts.push_back({"jurong", "changi", 5.0, 2.0});
  s = ValidateFaults(f, kNodes);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("link cut 1"), std::string::npos);

  f = {};
  f.link_cuts.push_back({"jurong", "jurong", 1.0, 2.0});
  EXPECT_FALSE(ValidateFaults(f, kNodes).ok());

  f = {};
  f.lidar_outages.push_back({"jurong", -1.0, 2.0});
  EXPECT_FALSE(ValidateFaults(f, kNodes).ok());

  f = {};
  f.kills.push_back({"changi", 3.0});
  f.link_cuts.push_back({"jurong", "", 1.0, std::numeric_limits<double>::infinity()});
  f.lidar_outages.push_back({"jurong", 0.0, 2.0});
  EXPECT_TRUE(ValidateFaults(f, kNodes).ok());
}

TEST(FaultsTest, LinkCutMatchesBothDirectionsAndWholeNodes) {
  FaultSchedule f;
  f.link_cuts.push_back({"jurong", "changi", 2.0, 5.0});
  f.link_cuts.push_back({"gcs", "", 10.0, 11.0});
  EXPECT_FALSE(LinkCutAt(f, "jurong", "changi", 1.99));
  EXPECT_TRUE(LinkCutAt(f, "jurong", "changi", 2.0));
  EXPECT_TRUE(LinkCutAt(f, "changi", "jurong", 4.99));
  EXPECT_FALSE(LinkCutAt(f, "changi", "jurong", 5.0));  // the end is open
  EXPECT_FALSE(LinkCutAt(f, "gcs", "jurong", 3.0));
  EXPECT_TRUE(LinkCutAt(f, "jurong", "gcs", 10.5));
  EXPECT_TRUE(LinkCutAt(f, "gcs", "changi", 10.5));
  EXPECT_FALSE(LinkCutAt(f, "jurong", "changi", 10.5));
}

std::shared_ptr<const Scenario> Wall() {
  auto built = Scenario::Build(testing::WallSpec());
  EXPECT_TRUE(built.ok()) << built.error().message;
  return *built;
}

// Both vehicles hover in sight of each other; jurong broadcasts every tick. With the link cut for
// [4, 8) s of mission time, changi hears nothing in that window and hears again afterwards.
TEST(FaultsTest, CutLinkDeliversNothingUntilRestored) {
  auto scenario = Wall();
  auto before = std::make_shared<int>(0);
  auto during = std::make_shared<int>(0);
  auto after = std::make_shared<int>(0);
  auto factory = Factory([=](const std::string& name) -> testing::ScriptedPlanner::Fn {
    if (name == "jurong") {
      return [](const Observation&) {
        PlannerOutput out = GoTo(Vec3(0, 0, 3));
        out.outbox.push_back(Message{"", kBroadcast, testing::Ping{2}});
        return out;
      };
    }
    return [=](const Observation& o) {
      const int n = static_cast<int>(o.inbox.size());
      // Messages are delivered at the next tick: allow one 0.1 s tick at each edge.
      if (o.mission_time_s > 1.0 && o.mission_time_s < 3.9) *before += n;
      if (o.mission_time_s > 4.15 && o.mission_time_s < 7.95) *during += n;
      if (o.mission_time_s > 8.2) *after += n;
      return GoTo(Vec3(0, 3, 3));
    };
  });
  MissionConfig config;
  config.faults.link_cuts.push_back({"changi", "jurong", 4.0, 8.0});
  auto result = RunMission(*scenario, config, factory);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_GT(*before, 20);
  EXPECT_EQ(*during, 0);
  EXPECT_GT(*after, 20);
  ASSERT_EQ(result->faults.size(), 2u);
  EXPECT_DOUBLE_EQ(result->faults[0].time_s, 4.0);
  EXPECT_EQ(result->faults[0].what, "link changi - jurong cut");
  EXPECT_DOUBLE_EQ(result->faults[1].time_s, 8.0);
  EXPECT_EQ(result->faults[1].what, "link changi - jurong restored");
}

TEST(FaultsTest, KilledVehicleFallsAndItsPlannerStops) {
  auto scenario = Wall();
  auto last_tick = std::make_shared<double>(0.0);
  auto factory = Factory([=](const std::string& name) -> testing::ScriptedPlanner::Fn {
    if (name == "jurong") return [](const Observation&) { return GoTo(Vec3(0, 0, 3)); };
    return [=](const Observation& o) {
      *last_tick = o.mission_time_s;
      return GoTo(Vec3(0, 3, 3));
    };
  });
  MissionConfig config;
  config.faults.kills.push_back({"changi", 5.0});
  auto result = RunMission(*scenario, config, factory);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(result->collisions.empty());
  EXPECT_EQ(result->vehicles_alive, 1u);
  EXPECT_TRUE(result->vehicles[0].alive);
  EXPECT_FALSE(result->vehicles[1].alive);
  EXPECT_TRUE(result->vehicles[1].killed_by_fault);
  EXPECT_LT(*last_tick, 5.0);
  EXPECT_GT(*last_tick, 4.8);
  EXPECT_LT(result->vehicles[1].final_position_m.z(), 0.5);  // fell to the ground
  ASSERT_EQ(result->faults.size(), 1u);
  EXPECT_EQ(result->faults[0].what, "kill changi");
}

TEST(FaultsTest, StoppedLidarDeliversNoScans) {
  auto scenario = Wall();
  auto scans_during = std::make_shared<int>(0);
  auto scans_after = std::make_shared<int>(0);
  auto factory = Factory([=](const std::string& name) -> testing::ScriptedPlanner::Fn {
    if (name == "changi") return [](const Observation&) { return GoTo(Vec3(0, 3, 3)); };
    return [=](const Observation& o) {
      const int n = static_cast<int>(o.scans.size());
      if (o.mission_time_s > 2.15 && o.mission_time_s < 5.95) *scans_during += n;
      if (o.mission_time_s > 6.2) *scans_after += n;
      return GoTo(Vec3(0, 0, 3));
    };
  });
  MissionConfig config;
  config.faults.lidar_outages.push_back({"jurong", 2.0, 6.0});
  auto result = RunMission(*scenario, config, factory);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_EQ(*scans_during, 0);
  EXPECT_GT(*scans_after, 50);
}

TEST(FaultsTest, UnknownVehicleInTheScheduleIsAnError) {
  auto scenario = Wall();
  MissionConfig config;
  config.faults.kills.push_back({"sentosa", 1.0});
  auto result =
      RunMission(*scenario, config,
                 Factory([](const std::string&) { return [](const Observation&) { return GoTo(Vec3(0, 0, 3)); }; }));
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().message.find("sentosa"), std::string::npos);
}

TEST(MissionProfileTest, BoxesEnteredAndPlannerTicksAreReported) {
  auto scenario = Wall();
  // changi flies into the box in front of the wall (x in [9, 12]); jurong stays out.
  auto factory = Factory([](const std::string& name) -> testing::ScriptedPlanner::Fn {
    if (name == "jurong") return [](const Observation&) { return GoTo(Vec3(0, 0, 3)); };
    return [](const Observation&) { return GoTo(Vec3(9.4, 3, 3)); };
  });
  auto result = RunMission(*scenario, MissionConfig{}, factory);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(result->vehicles[0].boxes_entered.empty());
  EXPECT_EQ(result->vehicles[1].boxes_entered, std::vector<int>{0});
  EXPECT_GT(result->profile.planner_ticks, 3u * 190u);  // 3 nodes at 10 Hz for about 20 s
  EXPECT_LE(result->profile.planner_tick_median_ms, result->profile.planner_tick_p99_ms);
  EXPECT_LE(result->profile.planner_tick_p99_ms, result->profile.planner_tick_max_ms);
}

}  // namespace
}  // namespace si::sim

namespace si::sim {
namespace {

TEST(FaultsYamlTest, ReadsEveryKind) {
  auto f = ParseFaultSchedule(R"(format_version: 1
faults:
  - {kind: kill, vehicle: changi, time_s: 225}
  - {kind: cut_links, vehicle: changi, from_s: 20, to_s: 220}
  - {kind: cut_links, vehicle: changi, other: jurong, from_s: 5.5, to_s: 6}
  - {kind: stop_lidar, vehicle: jurong, from_s: 100}
)",
                              "f.yaml");
  ASSERT_TRUE(f.ok()) << f.error().message;
  ASSERT_EQ(f->kills.size(), 1u);
  EXPECT_EQ(f->kills[0].vehicle, "changi");
  EXPECT_DOUBLE_EQ(f->kills[0].time_s, 225.0);
  ASSERT_EQ(f->link_cuts.size(), 2u);
  EXPECT_EQ(f->link_cuts[0].b, "");
  EXPECT_DOUBLE_EQ(f->link_cuts[0].to_s, 220.0);
  EXPECT_EQ(f->link_cuts[1].b, "jurong");
  EXPECT_DOUBLE_EQ(f->link_cuts[1].from_s, 5.5);
  ASSERT_EQ(f->lidar_outages.size(), 1u);
  EXPECT_TRUE(std::isinf(f->lidar_outages[0].to_s));
  EXPECT_NE(FaultScheduleJson(*f).find("\"to_s\":null"), std::string::npos);
}

TEST(FaultsYamlTest, BadFilesNameFileLineAndKey) {
  const auto error = [](const std::string& text) {
    auto f = ParseFaultSchedule(text, "f.yaml");
    EXPECT_FALSE(f.ok()) << text;
    return f.ok() ? std::string() : f.error().message;
  };
  std::string e = error("format_version: 1\nfaults:\n  - {kind: explode, vehicle: changi, time_s: 1}\n");
  EXPECT_NE(e.find("f.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("explode"), std::string::npos) << e;
  e = error("format_version: 1\nfaults:\n  - {kind: kill, vehicle: changi, time_s: 1, when: 3}\n");
  EXPECT_NE(e.find("when"), std::string::npos) << e;
  e = error("format_version: 1\nfaults:\n  - {kind: kill, time_s: 1}\n");
  EXPECT_NE(e.find("vehicle"), std::string::npos) << e;
  e = error("format_version: 1\nfaults:\n  - {kind: cut_links, vehicle: a, from_s: 5, to_s: 2}\n");
  EXPECT_NE(e.find("to_s"), std::string::npos) << e;
  e = error("format_version: 1\nfaults:\n  - {kind: kill, vehicle: a, time_s: -1}\n");
  EXPECT_NE(e.find("time_s"), std::string::npos) << e;
  e = error("format_version: 1\nfaults:\n  - {kind: kill, vehicle: a, time_s: .nan}\n");
  EXPECT_NE(e.find("time_s"), std::string::npos) << e;
  e = error("format_version: 2\nfaults: []\n");
  EXPECT_NE(e.find("format_version"), std::string::npos) << e;
  e = error("format_version: 1\n");
  EXPECT_NE(e.find("faults"), std::string::npos) << e;
  e = error("format_version: 1\nfaults: [\n");
  EXPECT_NE(e.find("f.yaml"), std::string::npos) << e;
}

}  // namespace
}  // namespace si::sim
