// The `caric` strategy under the faults of issue 7, on towers 2E3P for 900 s: a photographer or an
// explorer killed at 25% of the mission, a photographer's links cut, an explorer's lidar stopped.
// Every mission must end with the survivors home, no collision and no deadlock; losing a photographer
// at 25% must keep at least 60% of the fault-free score.

#include <gtest/gtest.h>

#include "towers_missions.h"

namespace si {
namespace {

constexpr double kLimit_s = 900.0;

using testing::ExpectSurvivorsHome;
using testing::Towers;

sim::MissionResult Fly(const Scenario& scenario, const sim::FaultSchedule& faults) {
  return testing::FlyCaric(scenario, sim::FleetSize{2, 3}, kLimit_s, faults);
}

// Names by role in the 2E3P fleet (explorers first, then photographers).
std::vector<std::string> Names(const Scenario& scenario) {
  std::vector<std::string> names;
  for (const auto& v : sim::SelectFleet(scenario, sim::FleetSize{2, 3})) names.push_back(v.name);
  return names;
}

TEST(CaricFaults, PhotographerLostAtAQuarterKeepsSixtyPercent) {
  auto scenario = Towers();
  const auto names = Names(*scenario);
  const sim::MissionResult clean = Fly(*scenario, {});
  sim::FaultSchedule faults;
  faults.kills.push_back({names[3], 0.25 * kLimit_s});
  const sim::MissionResult r = Fly(*scenario, faults);
  ExpectSurvivorsHome(r);
  EXPECT_EQ(r.vehicles_alive, 4u);
  ASSERT_EQ(r.faults.size(), 1u);
  EXPECT_GE(r.score, 0.6 * clean.score) << "fault-free " << clean.score;
}

TEST(CaricFaults, ExplorerLostAtAQuarterSurvivorsGoHome) {
  auto scenario = Towers();
  const auto names = Names(*scenario);
  sim::FaultSchedule faults;
  faults.kills.push_back({names[1], 0.25 * kLimit_s});
  const sim::MissionResult r = Fly(*scenario, faults);
  ExpectSurvivorsHome(r);
  EXPECT_EQ(r.vehicles_alive, 4u);
  EXPECT_GT(r.score, 0.0);
}

TEST(CaricFaults, CutLinksAndStoppedLidarDoNotStopTheMission) {
  auto scenario = Towers();
  const auto names = Names(*scenario);
  sim::FaultSchedule faults;
  faults.link_cuts.push_back({names[2], "", 200.0, 300.0});
  faults.lidar_outages.push_back({names[0], 200.0, 300.0});
  const sim::MissionResult r = Fly(*scenario, faults);
  ExpectSurvivorsHome(r);
  EXPECT_EQ(r.vehicles_alive, 5u);
  EXPECT_EQ(r.faults.size(), 4u);
  EXPECT_GE(r.score, 0.25 * r.max_score);
}

}  // namespace
}  // namespace si
