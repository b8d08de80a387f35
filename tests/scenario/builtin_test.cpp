// Sanity checks of the built-in scenarios: sizes, points on the surface with outward normals, boxes,
// spawns clear of the structure and in line of sight of the GCS, determinism, options and errors.

#include "scenario/builtin/builtin.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "world/ray_caster.h"

namespace si {
namespace {

struct Expectation {
  std::string name;
  std::size_t min_points;
  std::size_t max_points;
  std::size_t boxes;
  std::size_t explorers;
  std::size_t photographers;
  double time_limit_s;
  double r_des_mm_per_px;
};

// CARIC's published sizes (caric-benchmark.md section 7) are mbs 3,973 points / 4 boxes, crane
// 4,935 / 15, hangar 1,615 / 4.
const Expectation kExpectations[] = {
    {"towers", 3700, 4300, 4, 2, 3, 1800.0, 2.0},
    {"cranes", 4500, 5500, 15, 2, 3, 180.0, 1.5},
    {"hangar", 1400, 1800, 4, 1, 2, 180.0, 1.0},
};

std::shared_ptr<const Scenario> BuildOrDie(const std::string& name, const BuiltinOptions& options = {}) {
  auto spec = MakeBuiltinScenario(name, options);
  if (!spec) throw std::runtime_error(spec.error().message);
  auto scenario = Scenario::Build(std::move(spec).value());
  if (!scenario) throw std::runtime_error(scenario.error().message);
  return scenario.value();
}

// The winding number of the mesh around q, counted along a ray: +1 for each face crossed from its
// back (leaving a solid), -1 for each crossed from its front. The solids are closed and wound outward,
// so this is the number of solids holding q. The ray rises, so it never meets the ground at z = 0.
int WindingNumber(const RayCaster& caster, const Vec3& q) {
  const Vec3 direction = Vec3(0.2113, 0.3347, 0.9181).normalized();  // off every axis and face
  constexpr double kStep_m = 1e-4;                                    // past the face just crossed
  constexpr int kMaxCrossings = 10000;
  const TriangleMesh& mesh = caster.mesh();
  int winding = 0;
  Vec3 origin = q;
  for (int i = 0; i < kMaxCrossings; ++i) {
    const RayHit hit = caster.FirstHit(Ray{origin, direction});
    if (!hit.hit) return winding;
    const Vec3 a = mesh.Vertex(hit.triangle, 0);
    const Vec3 wound_normal = (mesh.Vertex(hit.triangle, 1) - a).cross(mesh.Vertex(hit.triangle, 2) - a);
    winding += wound_normal.dot(direction) > 0.0 ? 1 : -1;
    origin += (hit.distance_m + kStep_m) * direction;
  }
  ADD_FAILURE() << "ray from " << q.transpose() << " crosses more than " << kMaxCrossings << " faces";
  return winding;
}

class BuiltinScenarioTest : public ::testing::TestWithParam<Expectation> {
 protected:
  void SetUp() override { scenario_ = BuildOrDie(GetParam().name); }
  std::shared_ptr<const Scenario> scenario_;
};

TEST_P(BuiltinScenarioTest, BuildsWithTheExpectedSizesAndLimits) {
  const Expectation& e = GetParam();
  EXPECT_TRUE(IsBuiltinScenario(e.name));
  EXPECT_EQ(scenario_->name(), e.name);
  EXPECT_EQ(scenario_->spec().source, "builtin");
  const auto& points = scenario_->interest_points();
  EXPECT_GE(points.size(), e.min_points);
  EXPECT_LE(points.size(), e.max_points);
  EXPECT_EQ(scenario_->boxes().size(), e.boxes);
  for (std::size_t i = 0; i < points.size(); ++i) ASSERT_EQ(points[i].id, i);
  std::size_t explorers = 0;
  std::size_t photographers = 0;
  for (const auto& v : scenario_->vehicles()) {
    (v.role == Role::kExplorer ? explorers : photographers)++;
    EXPECT_DOUBLE_EQ(v.position_m.z(), 0.1) << v.name;
    EXPECT_DOUBLE_EQ(v.yaw_rad, 0.0) << v.name;
  }
  EXPECT_EQ(explorers, e.explorers);
  EXPECT_EQ(photographers, e.photographers);
  EXPECT_DOUBLE_EQ(scenario_->gcs_position_m().z(), 0.1);
  EXPECT_DOUBLE_EQ(scenario_->time_limit_s(), e.time_limit_s);
  EXPECT_DOUBLE_EQ(scenario_->r_des_mm_per_px(), e.r_des_mm_per_px);
}

TEST_P(BuiltinScenarioTest, PointsLieOnTheMeshInsideABox) {
  const RayCaster caster(scenario_->mesh());
  for (const auto& p : scenario_->interest_points()) {
    const auto distance = caster.ClosestDistance(p.position_m, 0.1);
    ASSERT_TRUE(distance.has_value()) << "point " << p.id << " at " << p.position_m.transpose();
    ASSERT_LE(*distance, 0.01) << "point " << p.id << " at " << p.position_m.transpose();
    bool in_a_box = false;
    for (const auto& box : scenario_->boxes()) in_a_box = in_a_box || box.Contains(p.position_m);
    ASSERT_TRUE(in_a_box) << "point " << p.id << " at " << p.position_m.transpose();
  }
}

TEST_P(BuiltinScenarioTest, PointsAreExactInFloat) {
  for (const auto& p : scenario_->interest_points()) {
    ASSERT_EQ(p.position_m.cast<float>().cast<double>(), p.position_m) << "point " << p.id;
    ASSERT_EQ(p.normal_W.cast<float>().cast<double>(), p.normal_W) << "point " << p.id;
  }
}

// A flipped normal puts p - d·n outside and p + d·n inside the structure; both are checked. d is
// below the 2 cm that points keep from other solids and thin enough for the sharpest edge (a fin's
// trailing edge) at the 5 cm that points keep from their face's edges.
TEST_P(BuiltinScenarioTest, NormalsAreUnitAndPointOutward) {
  constexpr double kProbe_m = 0.005;
  const RayCaster caster(scenario_->mesh());
  for (const auto& p : scenario_->interest_points()) {
    ASSERT_NEAR(p.normal_W.norm(), 1.0, 1e-6) << "point " << p.id;
    ASSERT_GE(WindingNumber(caster, p.position_m - kProbe_m * p.normal_W), 1)
        << "behind point " << p.id << " at " << p.position_m.transpose() << " n " << p.normal_W.transpose();
    ASSERT_EQ(WindingNumber(caster, p.position_m + kProbe_m * p.normal_W), 0)
        << "in front of point " << p.id << " at " << p.position_m.transpose() << " n " << p.normal_W.transpose();
  }
}

// Points face open space: a camera can look at them along their normal. Lattice braces leave their
// chords at an angle and overhang the chord faces next to the joints, so a few rays meet a brace
// within half a metre.
TEST_P(BuiltinScenarioTest, PointsFaceOpenSpace) {
  const RayCaster caster(scenario_->mesh());
  std::size_t blocked = 0;
  for (const auto& p : scenario_->interest_points()) {
    if (caster.FirstHit(Ray{p.position_m + 0.02 * p.normal_W, p.normal_W, 0.5}).hit) ++blocked;
  }
  EXPECT_LE(static_cast<double>(blocked), 0.05 * static_cast<double>(scenario_->interest_points().size()));
}

TEST_P(BuiltinScenarioTest, SpawnsAreClearAndSeeTheGcs) {
  const RayCaster caster(scenario_->mesh());
  const Vec3 gcs = scenario_->gcs_position_m();
  const Vec3 raise(0.0, 0.0, 0.2);
  // Structures keep several metres from every spawn (ground triangles do not count).
  constexpr double kClearance_m = 5.0;
  EXPECT_FALSE(caster.Overlaps(VerticalCylinder{gcs, kClearance_m, kClearance_m})) << "GCS";
  for (const auto& v : scenario_->vehicles()) {
    const VehicleModel& model = scenario_->model(v.role);
    EXPECT_FALSE(caster.Overlaps(VerticalCylinder{v.position_m, model.body_radius_m, model.body_half_height_m}))
        << v.name;
    EXPECT_FALSE(caster.Overlaps(VerticalCylinder{v.position_m, kClearance_m, kClearance_m})) << v.name;
    EXPECT_FALSE(caster.Occluded(Segment{gcs + raise, v.position_m + raise})) << v.name;
  }
}

TEST_P(BuiltinScenarioTest, GenerationIsDeterministic) {
  const auto again = MakeBuiltinScenario(GetParam().name);
  ASSERT_TRUE(again.ok());
  const ScenarioSpec& first = scenario_->spec();
  EXPECT_TRUE(again->mesh == first.mesh);
  EXPECT_TRUE(again->interest_points == first.interest_points);
  EXPECT_TRUE(again->boxes == first.boxes);
  EXPECT_TRUE(again->vehicles == first.vehicles);
  EXPECT_EQ(again->gcs_position_m, first.gcs_position_m);
}

TEST_P(BuiltinScenarioTest, PointSpacingSetsTheDensity) {
  const std::size_t dense = BuildOrDie(GetParam().name, {0.9})->interest_points().size();
  const std::size_t sparse = BuildOrDie(GetParam().name, {3.0})->interest_points().size();
  const std::size_t standard = scenario_->interest_points().size();
  EXPECT_GT(dense, standard);
  EXPECT_LT(sparse, standard);
  // The structure and boxes do not depend on the spacing.
  EXPECT_TRUE(BuildOrDie(GetParam().name, {3.0})->mesh() == scenario_->mesh());
}

INSTANTIATE_TEST_SUITE_P(All, BuiltinScenarioTest, ::testing::ValuesIn(kExpectations),
                         [](const ::testing::TestParamInfo<Expectation>& param) { return param.param.name; });

TEST(BuiltinScenariosTest, NamesListTowersFirst) {
  EXPECT_EQ(BuiltinScenarioNames(), (std::vector<std::string>{"towers", "cranes", "hangar"}));
  EXPECT_FALSE(IsBuiltinScenario("mbs"));
  EXPECT_FALSE(IsBuiltinScenario(""));
}

TEST(BuiltinScenariosTest, UnknownNameIsAnErrorListingTheValidNames) {
  const auto spec = MakeBuiltinScenario("pyramids");
  ASSERT_FALSE(spec.ok());
  const std::string& message = spec.error().message;
  EXPECT_NE(message.find("pyramids"), std::string::npos) << message;
  for (const auto& name : BuiltinScenarioNames()) EXPECT_NE(message.find(name), std::string::npos) << message;
}

TEST(BuiltinScenariosTest, BadPointSpacingIsAnError) {
  for (double spacing : {-1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                         -std::numeric_limits<double>::infinity(), 1e-3}) {
    const auto spec = MakeBuiltinScenario("towers", {spacing});
    ASSERT_FALSE(spec.ok()) << spacing;
    EXPECT_NE(spec.error().message.find("spacing"), std::string::npos) << spec.error().message;
  }
}

// Three towers, each rotated 15-35 degrees about z (each its own angle), under a deck whose top is
// 55-60 m above the ground.
TEST(BuiltinScenariosTest, TowersHaveThreeRotatedTowersUnderADeck) {
  const auto scenario = BuildOrDie("towers");
  std::set<long> tower_angles;
  std::size_t level_boxes = 0;
  for (const auto& box : scenario->boxes()) {
    // The box's angle off the world axes: a box looks the same every 90 degrees (sides swapped).
    const double quarter = std::fmod(std::fmod(RadToDeg(box.Yaw()), 90.0) + 90.0, 90.0);
    const double yaw = std::min(quarter, 90.0 - quarter);
    if (yaw < 1e-9) {
      ++level_boxes;
    } else {
      EXPECT_GE(yaw, 15.0);
      EXPECT_LE(yaw, 35.0);
      tower_angles.insert(std::lround(yaw * 1000.0));
    }
  }
  EXPECT_EQ(tower_angles.size(), 3u);
  EXPECT_EQ(level_boxes, 1u);
  const Aabb bounds = scenario->mesh().Bounds();
  EXPECT_GE(bounds.max_m.z(), 55.0);
  EXPECT_LE(bounds.max_m.z(), 60.0);
  EXPECT_GE(bounds.min_m.z(), 0.0);
}

}  // namespace
}  // namespace si
