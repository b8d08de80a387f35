// Whole missions of the `caric` strategy on the built-in `towers`:
//  - the quality bar of the seed-strategy issue (2E3P, 900 s);
//  - a regression floor on 1E1P, 400 s (score measured when the test was written, rounded down);
//  - a cut link: the photographer hears nothing for a long stretch and the team still finishes.

#include <gtest/gtest.h>

#include "planners/registry.h"
#include "scenario/builtin/builtin.h"
#include "sim/mission.h"

namespace si {
namespace {

std::shared_ptr<const Scenario> Towers() {
  auto spec = MakeBuiltinScenario("towers");
  EXPECT_TRUE(spec.ok()) << spec.error().message;
  auto scenario = Scenario::Build(*spec);
  EXPECT_TRUE(scenario.ok()) << scenario.error().message;
  return *scenario;
}

sim::MissionResult Fly(const Scenario& scenario, sim::FleetSize fleet, double time_limit_s,
                       const sim::FaultSchedule& faults = {}) {
  auto factory = planners::MakePlannerFactory("caric", std::nullopt);
  EXPECT_TRUE(factory.ok()) << factory.error().message;
  sim::MissionConfig config;
  config.strategy = "caric";
  config.fleet = fleet;
  config.time_limit_s = time_limit_s;
  config.faults = faults;
  auto result = sim::RunMission(scenario, config, *factory);
  EXPECT_TRUE(result.ok()) << result.error().message;
  return *result;
}

// Home: hovering above the start (within a metre horizontally), 2 m to 16 m above it (start + 3 m,
// stacked a voxel per vehicle that started nearby).
void ExpectEveryoneHome(const Scenario& scenario, const sim::MissionResult& r, sim::FleetSize fleet) {
  const auto spawns = sim::SelectFleet(scenario, fleet);
  ASSERT_EQ(spawns.size(), r.vehicles.size());
  for (std::size_t i = 0; i < spawns.size(); ++i) {
    const Vec3 d = r.vehicles[i].final_position_m - spawns[i].position_m;
    EXPECT_LT(d.head<2>().norm(), 1.0) << r.vehicles[i].name;
    EXPECT_GT(d.z(), 2.0) << r.vehicles[i].name;
    EXPECT_LT(d.z(), 16.0) << r.vehicles[i].name;
  }
}

TEST(CaricMission, Towers2E3PMeetsTheQualityBar) {
  auto scenario = Towers();
  const sim::FleetSize fleet{2, 3};
  const sim::MissionResult r = Fly(*scenario, fleet, 900.0);
  EXPECT_TRUE(r.collisions.empty());
  EXPECT_EQ(r.vehicles_alive, 5u);
  ExpectEveryoneHome(*scenario, r, fleet);
  std::vector<bool> visited(scenario->boxes().size(), false);
  for (const auto& v : r.vehicles) {
    EXPECT_TRUE(v.planner_error.empty()) << v.name << ": " << v.planner_error;
    for (int b : v.boxes_entered) visited[static_cast<std::size_t>(b)] = true;
  }
  for (std::size_t b = 0; b < visited.size(); ++b) EXPECT_TRUE(visited[b]) << "box " << b << " never entered";
  EXPECT_GE(r.score, 0.25 * r.max_score);
}

// Measured 326.1 when written (`run --scenario towers --fleet 1E1P --strategy caric --time-limit 400`).
TEST(CaricMission, Towers1E1PRegressionFloor) {
  auto scenario = Towers();
  const sim::MissionResult r = Fly(*scenario, sim::FleetSize{1, 1}, 400.0);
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
  const sim::MissionResult r = Fly(*scenario, fleet, 700.0, faults);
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
