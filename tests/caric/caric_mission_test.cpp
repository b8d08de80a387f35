// Whole missions of the `caric` strategy on the built-in `towers` (the quality bar and the fleet sizes
// are in caric_fleet_test.cpp):
//  - a regression floor on 1E1P, 400 s (score measured when the test was written, rounded down);
//  - a cut link: the photographer hears nothing for a long stretch and the team still finishes.

#include <gtest/gtest.h>

#include "towers_missions.h"

namespace si {
namespace {

using testing::ExpectEveryoneHome;
using testing::FlyCaric;
using testing::Towers;

// Measured 326.1 when written (`run --scenario towers --fleet 1E1P --strategy caric --time-limit 400`).
TEST(CaricMission, Towers1E1PRegressionFloor) {
  auto scenario = Towers();
  const sim::MissionResult r = FlyCaric(*scenario, sim::FleetSize{1, 1}, 400.0);
  EXPECT_TRUE(r.collisions.empty());
  EXPECT_EQ(r.vehicles_alive, 2u);
  for (const auto& v : r.vehicles) EXPECT_TRUE(v.planner_error.empty()) << v.name << ": " << v.planner_error;
  EXPECT_GE(r.score, 300.0);
}

// Every link of the photographer is down from 20 s to 220 s: no map, no command, no position reports
// reach it or come from it, across the time its explorer first tries to hand over the region. The
// mission must resume once the link is back: the photographer inspects (its own captures reach the
// GCS), and both are home at the end.
TEST(CaricMission, CutLinkDoesNotDeadlockTheTeam) {
  auto scenario = Towers();
  const sim::FleetSize fleet{1, 1};
  const auto spawns = sim::SelectFleet(*scenario, fleet);
  sim::FaultSchedule faults;
  faults.link_cuts.push_back({spawns[1].name, "", 20.0, 220.0});
  const sim::MissionResult r = FlyCaric(*scenario, fleet, 700.0, faults);
  EXPECT_TRUE(r.collisions.empty());
  EXPECT_EQ(r.vehicles_alive, 2u);
  ExpectEveryoneHome(*scenario, r, fleet);
  ASSERT_EQ(r.faults.size(), 2u);
  EXPECT_GT(r.vehicles[1].best_record_sum, 50.0);     // the photographer inspected
  EXPECT_FALSE(r.vehicles[1].boxes_entered.empty());  // inside a box
  EXPECT_GT(r.score, 300.0);
}

}  // namespace
}  // namespace si
