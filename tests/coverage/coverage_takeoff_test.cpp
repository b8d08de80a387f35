// The `coverage` take-off (coverage_takeoff.h): pairs spawned 1 m apart in each of 8 directions, the
// explorer's first leg (to the box beyond its photographer) and the photographer's (following it)
// toward each other: nobody collides, and both leave the spawn.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "coverage/coverage_config.h"
#include "scenario/scenario.h"
#include "sim/mission.h"
#include "strategies/registry.h"

namespace si {
namespace {

// A ground quad, a 10 m cube 30 m from the explorer's spawn along `toward` (beyond the photographer,
// spawned 1 m from the explorer that way), the GCS 3 m behind the explorer.
ScenarioSpec PairSpec(const Vec3& toward) {
  ScenarioSpec spec;
  spec.name = "pair";
  spec.source = "test";
  spec.mesh.AddTriangle(Vec3(-80, -80, 0), Vec3(80, -80, 0), Vec3(80, 80, 0));
  spec.mesh.AddTriangle(Vec3(-80, -80, 0), Vec3(80, 80, 0), Vec3(-80, 80, 0));
  const Vec3 centre = 30.0 * toward + Vec3(0, 0, 5);
  spec.mesh.AddAxisAlignedBox(centre - Vec3(5, 5, 5), centre + Vec3(5, 5, 5));
  OrientedBox box;
  box.center_m = centre;
  box.size_m = Vec3(12, 12, 12);
  spec.boxes.push_back(box);
  spec.interest_points.push_back({0, centre + Vec3(0, 0, 5), Vec3::UnitZ()});
  spec.gcs_position_m = Vec3(0, 0, 0.1) - 3.0 * toward;
  spec.vehicles.push_back({"jurong", Role::kExplorer, Vec3(0, 0, 0.1), 0.0});
  spec.vehicles.push_back({"changi", Role::kPhotographer, Vec3(0, 0, 0.1) + 1.0 * toward, 0.0});
  spec.time_limit_s = 40;
  spec.r_des_mm_per_px = 2.0;
  return spec;
}

TEST(CoverageTakeoff, PairsSpawnedOneMetreApartInEightDirectionsNeverCollide) {
  auto factory = strategies::MakePlannerFactory("coverage", std::nullopt);
  ASSERT_TRUE(factory.ok()) << factory.error().message;
  for (int k = 0; k < 8; ++k) {
    const double a = k * M_PI / 4.0;
    auto scenario = Scenario::Build(PairSpec(Vec3(std::cos(a), std::sin(a), 0.0)));
    ASSERT_TRUE(scenario.ok()) << scenario.error().message;
    sim::MissionConfig config;
    config.strategy = "coverage";
    config.threads = 1;
    auto r = sim::RunMission(**scenario, config, *factory);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_TRUE(r->collisions.empty()) << "direction " << k << ": " << r->collisions.size() << " collisions";
    for (const auto& v : r->vehicles) {
      EXPECT_TRUE(v.planner_error.empty()) << v.name << ": " << v.planner_error;
      EXPECT_GT(v.max_climb_m, 2.0) << "direction " << k << ": " << v.name << " never climbed";
    }
  }
}

TEST(CoverageTakeoff, TheBoundsAreReadAndValidated) {
  const auto c = coverage::ParseCoverageConfig("takeoff_clearance_m: 3\nwait_max_s: 30\nhome_max_s: 50\n", "c.yaml");
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_DOUBLE_EQ(c->takeoff_clearance_m, 3.0);
  EXPECT_DOUBLE_EQ(c->wait_max_s, 30.0);
  EXPECT_DOUBLE_EQ(c->home_max_s, 50.0);
  EXPECT_TRUE(c->Validate().ok());
  coverage::CoverageConfig bad;
  bad.takeoff_clearance_m = 1.0;  // bodies touch at 1.26 m
  EXPECT_FALSE(bad.Validate().ok());
  bad = coverage::CoverageConfig{};
  bad.wait_max_s = 0.0;
  EXPECT_FALSE(bad.Validate().ok());
}

}  // namespace
}  // namespace si
