#include "scenario/scenario.h"

#include <gtest/gtest.h>

namespace si {
namespace {

ScenarioSpec SmallSpec() {
  ScenarioSpec spec;
  spec.name = "small";
  spec.mesh.AddTriangle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0));
  spec.boxes.push_back(OrientedBox{});
  spec.interest_points.push_back({0, Vec3(0.2, 0.2, 0), Vec3::UnitZ()});
  spec.vehicles.push_back({"jurong", Role::kExplorer, Vec3(5, 5, 0.1), 0.0});
  spec.vehicles.push_back({"changi", Role::kPhotographer, Vec3(6, 5, 0.1), 0.0});
  spec.time_limit_s = 100;
  spec.r_des_mm_per_px = 2;
  return spec;
}

void ExpectError(ScenarioSpec spec, const std::string& fragment) {
  auto built = Scenario::Build(std::move(spec));
  ASSERT_FALSE(built.ok());
  EXPECT_NE(built.error().message.find(fragment), std::string::npos) << built.error().message;
}

TEST(ScenarioTest, BuildFreezesAValidSpec) {
  auto built = Scenario::Build(SmallSpec());
  ASSERT_TRUE(built.ok()) << built.error().message;
  const Scenario& s = **built;
  EXPECT_EQ(s.name(), "small");
  EXPECT_EQ(s.vehicles().size(), 2u);
  EXPECT_DOUBLE_EQ(s.model(Role::kExplorer).body_radius_m, 0.63);
  EXPECT_DOUBLE_EQ(s.model(Role::kPhotographer).body_radius_m, 0.32);
  EXPECT_DOUBLE_EQ(s.model(Role::kPhotographer).max_tilt_deg, 55.0);
}

TEST(ScenarioTest, BuildRejectsEachKindOfBadValue) {
  auto spec = SmallSpec();
  spec.mesh = TriangleMesh{};
  ExpectError(spec, "no triangles");

  spec = SmallSpec();
  spec.boxes[0].size_m.z() = 0;
  ExpectError(spec, "box 0: size");

  spec = SmallSpec();
  spec.interest_points[0].normal_W = Vec3(0, 0, 2);
  ExpectError(spec, "expected a unit vector");

  spec = SmallSpec();
  spec.interest_points[0].position_m.x() = std::numeric_limits<double>::infinity();
  ExpectError(spec, "interest point 0: position is not finite");

  spec = SmallSpec();
  spec.vehicles[1].name = "jurong";
  ExpectError(spec, "duplicate vehicle name 'jurong'");

  spec = SmallSpec();
  spec.time_limit_s = -1;
  ExpectError(spec, "time limit");

  spec = SmallSpec();
  spec.r_des_mm_per_px = 0;
  ExpectError(spec, "r_des");

  spec = SmallSpec();
  spec.vehicles.clear();
  ExpectError(spec, "no vehicles");

  spec = SmallSpec();
  spec.camera.hfov_deg = 200;
  ExpectError(spec, "FOV");
}

}  // namespace
}  // namespace si
