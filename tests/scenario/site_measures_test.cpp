// scenario/site_measures.h on a tiny hand-worked site, and on the CARIC mbs and crane sites when a
// caric_mission checkout lies beside the repository (the numbers of issue 25's table).

#include "scenario/site_measures.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "scenario/load.h"
#include "test_util.h"

namespace si {
namespace {

// A 10 m × 10 m wall at x = 10 (z 1..11) in one box, a 6 m² triangle outside it standing between the
// spawns and the box, a ground quad, two interest points (one facing the wall 9 m away, one facing
// the ground), two spawns 1.2 m apart and the GCS in the box's footprint.
ScenarioSpec TinySite() {
  ScenarioSpec spec;
  spec.name = "tiny";
  spec.source = "test";
  spec.mesh.AddTriangle(Vec3(10, -5, 1), Vec3(10, 5, 1), Vec3(10, 5, 11));
  spec.mesh.AddTriangle(Vec3(10, -5, 1), Vec3(10, 5, 11), Vec3(10, -5, 11));
  spec.mesh.AddTriangle(Vec3(0, -3, 0.5), Vec3(0, 3, 0.5), Vec3(0, 0, 2.5));
  spec.mesh.AddTriangle(Vec3(-30, -30, 0), Vec3(30, -30, 0), Vec3(30, 30, 0));
  spec.mesh.AddTriangle(Vec3(-30, -30, 0), Vec3(30, 30, 0), Vec3(-30, 30, 0));
  spec.boxes = {OrientedBox{Vec3(10, 0, 6), Vec3(2, 12, 12), Mat3::Identity()}};
  spec.interest_points = {InterestPoint{0, Vec3(1, 0, 5), Vec3::UnitX()},
                          InterestPoint{1, Vec3(1, 0, 5), -Vec3::UnitZ()}};
  spec.gcs_position_m = Vec3(9.5, 3, 0.1);
  spec.vehicles = {VehicleSpawn{"a", Role::kExplorer, Vec3(-5, 0, 0.1), 0.0},
                   VehicleSpawn{"b", Role::kPhotographer, Vec3(-5, 1.2, 0.1), 0.0}};
  spec.time_limit_s = 12.0;
  spec.r_des_mm_per_px = 1.5;
  return spec;
}

TEST(SiteMeasures, HandWorkedNumbersOnATinySite) {
  const auto scenario = Scenario::Build(TinySite());
  ASSERT_TRUE(scenario.ok()) << scenario.error().message;
  const SiteMeasures m = MeasureSite(**scenario);
  EXPECT_NEAR(m.closest_spawns_m, 1.2, 1e-9);
  EXPECT_EQ(m.spawns_or_gcs_under_box, 1);  // the GCS
  EXPECT_EQ(m.spawns_and_gcs, 3);
  EXPECT_NEAR(m.surface_outside_boxes_share, 6.0 / 106.0, 1e-9);  // ground excluded
  EXPECT_NEAR(m.hidden_faces_share, 0.5, 1e-12);                  // the ground hides nothing
  EXPECT_EQ(m.triangles, 5u);
  EXPECT_NEAR(m.box_area_per_s_m2, 24.0 / 12.0, 1e-12);
  EXPECT_FALSE(m.boxes_overlap);
  EXPECT_NEAR(m.centre_distance_m, 10.0, 1e-9);
  EXPECT_TRUE(m.line_of_sight_blocked);  // spawn -> box through the triangle at x = 0
}

TEST(SiteMeasures, NothingBlocksTheSightWithoutTheTriangleAndASecondBoxOverlaps) {
  ScenarioSpec spec = TinySite();
  spec.mesh.triangles.erase(spec.mesh.triangles.begin() + 2);
  spec.boxes.push_back(OrientedBox{Vec3(10, 5, 6), Vec3(2, 4, 12), Mat3::Identity()});
  const auto scenario = Scenario::Build(std::move(spec));
  ASSERT_TRUE(scenario.ok()) << scenario.error().message;
  const SiteMeasures m = MeasureSite(**scenario);
  EXPECT_FALSE(m.line_of_sight_blocked);
  EXPECT_TRUE(m.boxes_overlap);
  EXPECT_NEAR(m.surface_outside_boxes_share, 0.0, 1e-12);
  EXPECT_NEAR(m.centre_distance_m, std::hypot(10.0, 0.5), 1e-9);  // xy extent y -6..7
}

TEST(SiteMeasures, BoxesOverlapOnlyWhenTheyShareAVolume) {
  const OrientedBox unit{Vec3::Zero(), Vec3::Ones(), Mat3::Identity()};
  const auto at = [](double x, double yaw) {
    return OrientedBox{Vec3(x, 0, 0), Vec3::Ones(), Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix()};
  };
  EXPECT_TRUE(BoxesOverlap(unit, at(0.5, 0.0)));
  EXPECT_FALSE(BoxesOverlap(unit, at(1.0, 0.0)));     // touching
  EXPECT_TRUE(BoxesOverlap(unit, at(1.1, kPi / 4)));  // 0.5 + 0.707 > 1.1
  EXPECT_FALSE(BoxesOverlap(unit, at(1.25, kPi / 4)));
}

// Issue 25's table: closest spawns 1.0 / 4.0 m, 67,956 / 79,874 triangles, 67% / 73% hidden, 20% /
// 15% of the surface outside the boxes.
TEST(SiteMeasures, TheCaricSitesGiveTheIssuesNumbers) {
  const auto caric = testing::CaricMissionDir();
  if (!caric) GTEST_SKIP() << "no caric_mission checkout (set CARIC_DIR, or put it at ../shared/caric_mission)";
  const std::filesystem::path dir = *caric;
  struct Row {
    const char* name;
    double closest_m;
    std::size_t triangles;
    double hidden;
    double outside;
  };
  for (const Row& row : {Row{"mbs", 1.0, 67956, 0.67, 0.20}, Row{"crane", 4.0, 79874, 0.73, 0.15}}) {
    const auto scenario = LoadScenario(row.name, dir);
    ASSERT_TRUE(scenario.ok()) << scenario.error().message;
    const SiteMeasures m = MeasureSite(**scenario);
    EXPECT_NEAR(m.closest_spawns_m, row.closest_m, 0.05) << row.name;
    EXPECT_EQ(m.triangles, row.triangles) << row.name;
    EXPECT_NEAR(m.hidden_faces_share, row.hidden, 0.05) << row.name;
    EXPECT_NEAR(m.surface_outside_boxes_share, row.outside, 0.05) << row.name;
    std::printf("%s: closest %.2f m, under box %d of %d, outside %.3f, hidden %.3f, %zu triangles\n", row.name,
                m.closest_spawns_m, m.spawns_or_gcs_under_box, m.spawns_and_gcs, m.surface_outside_boxes_share,
                m.hidden_faces_share, m.triangles);
  }
}

}  // namespace
}  // namespace si
