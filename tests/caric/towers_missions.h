#pragma once
// Whole `caric` missions on the built-in `towers`, shared by the mission, fleet and fault tests.

#include <gtest/gtest.h>

#include <memory>

#include "scenario/builtin/builtin.h"
#include "sim/mission.h"
#include "strategies/registry.h"

namespace si::testing {

inline std::shared_ptr<const Scenario> Towers() {
  auto spec = MakeBuiltinScenario("towers");
  EXPECT_TRUE(spec.ok()) << spec.error().message;
  auto scenario = Scenario::Build(*spec);
  EXPECT_TRUE(scenario.ok()) << scenario.error().message;
  return *scenario;
}

// One mission of the `caric` strategy with its default (paper) configuration.
inline sim::MissionResult FlyCaric(const Scenario& scenario, sim::FleetSize fleet, double time_limit_s,
                                   const sim::FaultSchedule& faults = {}) {
  auto factory = strategies::MakePlannerFactory("caric", std::nullopt);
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

// Survivors (not killed by a fault) alive, home, without a planner error; nobody collided.
inline void ExpectSurvivorsHome(const sim::MissionResult& r) {
  EXPECT_TRUE(r.collisions.empty());
  for (const auto& v : r.vehicles) {
    EXPECT_TRUE(v.planner_error.empty()) << v.name << ": " << v.planner_error;
    if (v.killed_by_fault) continue;
    EXPECT_TRUE(v.alive) << v.name;
    EXPECT_TRUE(v.ended_home) << v.name << " ended at " << v.final_position_m.transpose();
  }
}

// Everyone alive and home: hovering above its start (within a metre horizontally), 2 m to 16 m above it
// (start + 3 m, stacked a voxel per vehicle that started nearby).
inline void ExpectEveryoneHome(const Scenario& scenario, const sim::MissionResult& r, sim::FleetSize fleet) {
  const auto spawns = sim::SelectFleet(scenario, fleet);
  ASSERT_EQ(spawns.size(), r.vehicles.size());
  for (std::size_t i = 0; i < spawns.size(); ++i) {
    EXPECT_TRUE(r.vehicles[i].alive) << r.vehicles[i].name;
    const Vec3 d = r.vehicles[i].final_position_m - spawns[i].position_m;
    EXPECT_LT(d.head<2>().norm(), 1.0) << r.vehicles[i].name;
    EXPECT_GT(d.z(), 2.0) << r.vehicles[i].name;
    EXPECT_LT(d.z(), 16.0) << r.vehicles[i].name;
  }
}

}  // namespace si::testing
