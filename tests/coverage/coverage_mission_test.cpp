// The `coverage` strategy's missions on the built-ins, with the coverage issue's bars: towers 2E3P 900 s
// at 80% of the maximum and 1487.5 (`caric`'s final score) by 300 s, cranes 2E3P at 25%, hangar 1E2P at
// 30% in their 180 s; a photographer killed at 25% of the mission costs at most 15%, and an explorer
// killed early leaves a team that maps its boxes too. Every run: no collision, no planner error, every
// survivor home.

#include <gtest/gtest.h>

#include <string>

#include "scenario/builtin/builtin.h"
#include "sim/faults_yaml.h"
#include "sim/mission.h"
#include "strategies/registry.h"

namespace si {
namespace {

sim::MissionResult Fly(const std::string& scenario_name, sim::FleetSize fleet, double time_limit_s,
                       const std::string& faults_yaml = "") {
  auto spec = MakeBuiltinScenario(scenario_name);
  EXPECT_TRUE(spec.ok()) << spec.error().message;
  auto scenario = Scenario::Build(*spec);
  EXPECT_TRUE(scenario.ok()) << scenario.error().message;
  auto factory = strategies::MakePlannerFactory("coverage", std::nullopt);
  EXPECT_TRUE(factory.ok()) << factory.error().message;
  sim::MissionConfig config;
  config.strategy = "coverage";
  config.fleet = fleet;
  config.time_limit_s = time_limit_s;
  if (!faults_yaml.empty()) {
    auto faults = sim::ParseFaultSchedule(faults_yaml, "faults.yaml");
    EXPECT_TRUE(faults.ok()) << faults.error().message;
    config.faults = *faults;
  }
  auto result = sim::RunMission(**scenario, config, *factory);
  EXPECT_TRUE(result.ok()) << result.error().message;
  return *result;
}

void ExpectSafeAndHome(const sim::MissionResult& r, std::size_t alive) {
  EXPECT_TRUE(r.collisions.empty());
  EXPECT_EQ(r.vehicles_alive, alive);
  for (const auto& v : r.vehicles) {
    EXPECT_TRUE(v.planner_error.empty()) << v.name << ": " << v.planner_error;
    if (v.alive) {
      EXPECT_TRUE(v.ended_home) << v.name << " at " << v.final_position_m.transpose();
    }
  }
}

double ScoreAt(const sim::MissionResult& r, double time_s) {
  double score = 0.0;
  for (const auto& [t, s] : r.timeline) {
    if (t <= time_s) score = s;
  }
  return score;
}

const sim::MissionResult& Towers2E3P() {
  static const sim::MissionResult r = Fly("towers", {2, 3}, 900.0);
  return r;
}

TEST(CoverageMissions, Towers2E3PReachesItsBarsSafely) {
  const sim::MissionResult& r = Towers2E3P();
  ExpectSafeAndHome(r, 5);
  EXPECT_GE(r.score, 0.80 * r.max_score);
  EXPECT_GE(ScoreAt(r, 300.0), 1487.5);
}

TEST(CoverageMissions, Cranes2E3PReachesAQuarterSafely) {
  const sim::MissionResult r = Fly("cranes", {2, 3}, 180.0);
  ExpectSafeAndHome(r, 5);
  EXPECT_GE(r.score, 0.25 * r.max_score);
}

TEST(CoverageMissions, Hangar1E2PReachesThirtyPercentSafely) {
  const sim::MissionResult r = Fly("hangar", {1, 2}, 180.0);
  ExpectSafeAndHome(r, 3);
  EXPECT_GE(r.score, 0.30 * r.max_score);
}

TEST(CoverageMissions, APhotographerLostAtAQuarterCostsAtMostFifteenPercent) {
  // changi is raffles' teammate; the others take its views over. Fault-free: the first test's run.
  const sim::MissionResult& clean = Towers2E3P();
  const sim::MissionResult r =
      Fly("towers", {2, 3}, 900.0, "format_version: 1\nfaults:\n  - {kind: kill, vehicle: changi, time_s: 225}\n");
  ExpectSafeAndHome(r, 4);
  EXPECT_GE(r.score, 0.85 * clean.score);
}

TEST(CoverageMissions, AnExplorerLostEarlyLeavesATeamThatMapsItsBoxes) {
  // jurong falls at 60 s, before its first plan: its photographers join raffles, which maps jurong's
  // boxes as well; without that, half of the structure would never be planned (about 40% of the maximum).
  const sim::MissionResult r =
      Fly("towers", {2, 3}, 900.0, "format_version: 1\nfaults:\n  - {kind: kill, vehicle: jurong, time_s: 60}\n");
  ExpectSafeAndHome(r, 4);
  EXPECT_GE(r.score, 0.80 * r.max_score);
}

}  // namespace
}  // namespace si
