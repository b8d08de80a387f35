#include "scenario/scenario_yaml.h"

#include <gtest/gtest.h>

#include "scenario/builtin/builtin.h"
#include "scenario/pcd.h"
#include "test_util.h"

namespace si {
namespace {

constexpr const char* kSiteYaml = R"(format_version: 1
name: site
meshes:
  - file: meshes/block.obj
  - file: meshes/block.obj
    position_m: [10, 0, 0]
    rpy_deg: [0, 0, 90]
    scale: [2, 2, 2]
interest_points: site_points.pcd
boxes:
  - {center_m: [0.5, 0.5, 0.5], size_m: [3, 3, 3]}
  - center_m: [10, 1, 1]
    size_m: [4, 4, 4]
    yaw_deg: 90
gcs_m: [-5, 0, 0.1]
vehicles:
  - {name: jurong, role: explorer, position_m: [-3, 0, 0.1]}
  - {name: changi, role: photographer, position_m: [-3, 2, 0.1], yaw_deg: 90}
time_limit_s: 120
r_des_mm_per_px: 1.5
camera: {hfov_deg: 70}
photographer: {max_tilt_deg: 50}
)";

// A unit cube as OBJ quads.
constexpr const char* kCubeObj =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

class ScenarioYamlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_.Write("meshes/block.obj", kCubeObj);
    std::vector<InterestPoint> points = {{0, Vec3(0.5, 0.5, 1), Vec3::UnitZ()}, {1, Vec3(1, 0.5, 0.5), Vec3::UnitX()}};
    dir_.Write("site_points.pcd", EncodeInterestPointsPcd(points));
  }

  // Loads kSiteYaml with `from` replaced by `to` and returns the error message ("" if it loaded).
  std::string ErrorWith(const std::string& from, const std::string& to) {
    std::string text = kSiteYaml;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    auto loaded = LoadScenarioYaml(dir_.Write("edited.yaml", text));
    return loaded.ok() ? "" : loaded.error().message;
  }

  testing::TempDir dir_;
};

TEST_F(ScenarioYamlTest, LoadsMeshesPointsBoxesAndOverrides) {
  auto loaded = LoadScenarioYaml(dir_.Write("site.yaml", kSiteYaml));
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const ScenarioSpec& s = *loaded;
  EXPECT_EQ(s.name, "site");
  EXPECT_EQ(s.mesh.TriangleCount(), 24u);  // two cubes of 6 quads
  // Second cube: scaled by 2, turned 90° about z, moved to x = 10. Its corner (1,0,0) -> (10, 2, 0).
  EXPECT_TRUE(s.mesh.vertices_m[9].cast<double>().isApprox(Vec3(10, 2, 0), 1e-6));
  ASSERT_EQ(s.interest_points.size(), 2u);
  EXPECT_EQ(s.interest_points[1].normal_W, Vec3::UnitX());
  ASSERT_EQ(s.boxes.size(), 2u);
  EXPECT_NEAR(RadToDeg(s.boxes[1].Yaw()), 90.0, 1e-9);
  EXPECT_EQ(s.gcs_position_m, Vec3(-5, 0, 0.1));
  ASSERT_EQ(s.vehicles.size(), 2u);
  EXPECT_EQ(s.vehicles[1].role, Role::kPhotographer);
  EXPECT_NEAR(s.vehicles[1].yaw_rad, kPi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(s.time_limit_s, 120);
  EXPECT_DOUBLE_EQ(s.r_des_mm_per_px, 1.5);
  EXPECT_DOUBLE_EQ(s.camera.hfov_deg, 70);
  EXPECT_DOUBLE_EQ(s.camera.vfov_deg, 60);  // untouched default
  EXPECT_DOUBLE_EQ(s.photographer.max_tilt_deg, 50);
}

TEST_F(ScenarioYamlTest, UnknownAndMissingKeysNameTheKeyAndLine) {
  std::string e = ErrorWith("time_limit_s: 120", "time_limit_s: 120\ntime_limt_s: 5");
  EXPECT_NE(e.find("line 20: unknown key 'time_limt_s'"), std::string::npos) << e;

  e = ErrorWith("r_des_mm_per_px: 1.5\n", "");
  EXPECT_NE(e.find("missing required key 'r_des_mm_per_px'"), std::string::npos) << e;

  e = ErrorWith("{center_m: [0.5, 0.5, 0.5], size_m: [3, 3, 3]}", "{center_m: [0.5, 0.5, 0.5], size_m: [3, 3, 3], colour: red}");
  EXPECT_NE(e.find("unknown key 'boxes[0].colour'"), std::string::npos) << e;

  e = ErrorWith("camera: {hfov_deg: 70}", "camera: {hfov: 70}");
  EXPECT_NE(e.find("unknown key 'camera.hfov'"), std::string::npos) << e;
}

TEST_F(ScenarioYamlTest, BadValuesAreErrors) {
  std::string e = ErrorWith("size_m: [3, 3, 3]", "size_m: [3, 0, 3]");
  EXPECT_NE(e.find("size must be three finite numbers > 0"), std::string::npos) << e;

  e = ErrorWith("size_m: [3, 3, 3]", "size_m: [3, 3]");
  EXPECT_NE(e.find("'boxes[0].size_m': expected a list of 3 numbers"), std::string::npos) << e;

  e = ErrorWith("time_limit_s: 120", "time_limit_s: soon");
  EXPECT_NE(e.find("'time_limit_s': expected a finite number"), std::string::npos) << e;

  e = ErrorWith("time_limit_s: 120", "time_limit_s: .nan");
  EXPECT_NE(e.find("expected a finite number"), std::string::npos) << e;

  e = ErrorWith("role: photographer", "role: pilot");
  EXPECT_NE(e.find("expected 'explorer' or 'photographer', got 'pilot'"), std::string::npos) << e;

  e = ErrorWith("yaw_deg: 90\ngcs_m", "yaw_deg: 90\n    rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1]\ngcs_m");
  EXPECT_NE(e.find("either 'rotation' or 'yaw_deg'"), std::string::npos) << e;

  e = ErrorWith("format_version: 1", "format_version: 7");
  EXPECT_NE(e.find("format_version 7 is not supported"), std::string::npos) << e;

  e = ErrorWith("name: site", "name: [site");
  EXPECT_NE(e.find("not valid YAML"), std::string::npos) << e;
}

TEST_F(ScenarioYamlTest, MissingReferencedFilesAreNamed) {
  std::string e = ErrorWith("file: meshes/block.obj\n  - file", "file: meshes/gone.stl\n  - file");
  EXPECT_NE(e.find("gone.stl: file not found"), std::string::npos) << e;
  e = ErrorWith("interest_points: site_points.pcd", "interest_points: nothing.pcd");
  EXPECT_NE(e.find("nothing.pcd: file not found"), std::string::npos) << e;
  auto missing = LoadScenarioYaml(dir_ / "absent.yaml");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("absent.yaml: file not found"), std::string::npos);
}

TEST(ScenarioYamlGeneratorTest, GeneratorWithOverrides) {
  testing::TempDir dir;
  const auto path = dir.Write("gen.yaml",
                              "format_version: 1\ngenerator: {name: hangar}\nname: hangar-short\ntime_limit_s: 60\n");
  auto loaded = LoadScenarioYaml(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  auto builtin = MakeBuiltinScenario("hangar");
  ASSERT_TRUE(builtin.ok());
  EXPECT_EQ(loaded->name, "hangar-short");
  EXPECT_DOUBLE_EQ(loaded->time_limit_s, 60);
  EXPECT_EQ(loaded->interest_points, builtin->interest_points);
  EXPECT_EQ(loaded->vehicles, builtin->vehicles);

  auto bad = LoadScenarioYaml(dir.Write("bad.yaml", "format_version: 1\ngenerator: {name: castle}\n"));
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("castle"), std::string::npos) << bad.error().message;

  auto mixed = LoadScenarioYaml(dir.Write("mixed.yaml", "format_version: 1\ngenerator: {name: towers}\nboxes: []\n"));
  ASSERT_FALSE(mixed.ok());
  EXPECT_NE(mixed.error().message.find("cannot be used with 'generator'"), std::string::npos);
}

// The in-memory parser (the fuzz target's entry point) reads what the file loader reads, with files
// relative to the folder of the path it is given, and names that path in errors.
TEST_F(ScenarioYamlTest, ParsesTextLikeTheFileLoader) {
  auto loaded = LoadScenarioYaml(dir_.Write("site.yaml", kSiteYaml));
  auto parsed = ParseScenarioYaml(kSiteYaml, dir_ / "site.yaml");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_TRUE(parsed.ok()) << parsed.error().message;
  EXPECT_EQ(parsed->mesh, loaded->mesh);
  EXPECT_EQ(parsed->vehicles, loaded->vehicles);
  EXPECT_EQ(parsed->boxes.size(), loaded->boxes.size());
  EXPECT_EQ(parsed->source, loaded->source);

  auto elsewhere = ParseScenarioYaml(kSiteYaml, dir_ / "other" / "site.yaml");
  ASSERT_FALSE(elsewhere.ok());
  EXPECT_NE(elsewhere.error().message.find("block.obj"), std::string::npos) << elsewhere.error().message;
  for (const std::string& text : {std::string(""), std::string("[: ]"), std::string(100000, '[')}) {
    auto bad = ParseScenarioYaml(text, "in/memory.yaml");
    ASSERT_FALSE(bad.ok()) << text.substr(0, 20);
    EXPECT_NE(bad.error().message.find("in/memory.yaml"), std::string::npos) << bad.error().message;
  }
}

}  // namespace
}  // namespace si
