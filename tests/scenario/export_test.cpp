#include "scenario/export.h"

#include <gtest/gtest.h>

#include "scenario/builtin/builtin.h"
#include "scenario/load.h"
#include "scenario/scenario_yaml.h"
#include "test_util.h"

namespace si {
namespace {

// The triangles as coordinate triples: STL stores no shared vertices, so compare geometry, not indices.
std::vector<std::array<Vec3f, 3>> Soup(const TriangleMesh& mesh) {
  std::vector<std::array<Vec3f, 3>> soup;
  for (const auto& t : mesh.triangles) soup.push_back({mesh.vertices_m[t[0]], mesh.vertices_m[t[1]], mesh.vertices_m[t[2]]});
  return soup;
}

class ExportTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ExportTest, BuiltinScenarioLoadsBackIdentically) {
  auto original = MakeBuiltinScenario(GetParam());
  ASSERT_TRUE(original.ok()) << original.error().message;
  testing::TempDir dir;
  auto files = ExportScenario(*original, dir / "export");
  ASSERT_TRUE(files.ok()) << files.error().message;
  EXPECT_EQ(files->mesh.filename(), GetParam() + ".stl");
  EXPECT_EQ(files->interest_points.filename(), GetParam() + "_interest_points.pcd");

  auto loaded = LoadScenarioSpec(files->yaml.string(), std::nullopt);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->name, original->name);
  EXPECT_TRUE(Soup(loaded->mesh) == Soup(original->mesh));
  EXPECT_EQ(loaded->interest_points, original->interest_points);
  EXPECT_EQ(loaded->boxes, original->boxes);
  EXPECT_EQ(loaded->vehicles, original->vehicles);
  EXPECT_EQ(loaded->gcs_position_m, original->gcs_position_m);
  EXPECT_EQ(loaded->time_limit_s, original->time_limit_s);
  EXPECT_EQ(loaded->r_des_mm_per_px, original->r_des_mm_per_px);
  EXPECT_EQ(loaded->camera, original->camera);
  EXPECT_EQ(loaded->gimbal, original->gimbal);
  EXPECT_EQ(loaded->explorer, original->explorer);
  EXPECT_EQ(loaded->photographer, original->photographer);
}

INSTANTIATE_TEST_SUITE_P(AllBuiltins, ExportTest, ::testing::ValuesIn(BuiltinScenarioNames()));

}  // namespace
}  // namespace si
