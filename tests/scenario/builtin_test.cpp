// Sanity checks of the built-in scenarios: sizes, points on the surface with outward normals, boxes,
// spawns clear of the structure and in line of sight of the GCS, determinism, options and errors.

#include "scenario/builtin/builtin.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <ostream>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "world/ray_caster.h"
#include "world/triangle_geometry.h"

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
  double max_blocked_fraction;  // of points whose normal ray meets the mesh within 0.5 m
};

// CARIC's published sizes (docs/caric-rules.md §13) are mbs 3,973 points / 4 boxes, crane
// 4,935 / 15, hangar 1,615 / 4. towers-dense keeps the towers' boxes and limits.
const Expectation kExpectations[] = {
    {"towers", 3700, 4300, 4, 2, 3, 1800.0, 2.0, 0.01},
    {"cranes", 4500, 5500, 15, 2, 3, 180.0, 1.5, 0.2},
    {"hangar", 1400, 1800, 4, 1, 2, 180.0, 1.0, 0.01},
    {"towers-dense", 4300, 5000, 4, 2, 3, 1800.0, 2.0, 0.01},
};

// gtest prints a parameter that fails by this.
void PrintTo(const Expectation& e, std::ostream* os) { *os << e.name; }

std::shared_ptr<const Scenario> BuildOrDie(const std::string& name, const BuiltinOptions& options = {}) {
  auto spec = MakeBuiltinScenario(name, options);
  if (!spec) throw std::runtime_error(spec.error().message);
  auto scenario = Scenario::Build(std::move(spec).value());
  if (!scenario) throw std::runtime_error(scenario.error().message);
  return scenario.value();
}

// The winding number of the mesh around q, counted along a ray: +1 for each face crossed from its
// back (leaving a solid), -1 for each crossed from its front. The solids are closed and wound outward,
// so this is the number of solids holding q. Every triangle is tested (no first-hit stepping, which
// would skip a second face crossed a hair later where two solids' faces meet). The ray rises, so it
// never meets the ground at z = 0; it grows in x, y and z, so it misses every triangle lying wholly
// below q in one of them.
int WindingNumber(const TriangleMesh& mesh, const Vec3& q) {
  const Vec3 direction = Vec3(0.2113, 0.3347, 0.9181).normalized();  // off every axis and face
  int winding = 0;
  for (std::uint32_t t = 0; t < mesh.TriangleCount(); ++t) {
    const Vec3 a = mesh.Vertex(t, 0);
    const Vec3 b = mesh.Vertex(t, 1);
    const Vec3 c = mesh.Vertex(t, 2);
    if ((a.cwiseMax(b).cwiseMax(c).array() < q.array()).any()) continue;
    if (!IntersectRayTriangle(q, direction, a, b, c)) continue;
    winding += (b - a).cross(c - a).dot(direction) > 0.0 ? 1 : -1;
  }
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
  for (const auto& p : scenario_->interest_points()) {
    ASSERT_NEAR(p.normal_W.norm(), 1.0, 1e-6) << "point " << p.id;
    ASSERT_GE(WindingNumber(scenario_->mesh(), p.position_m - kProbe_m * p.normal_W), 1)
        << "behind point " << p.id << " at " << p.position_m.transpose() << " n " << p.normal_W.transpose();
    ASSERT_EQ(WindingNumber(scenario_->mesh(), p.position_m + kProbe_m * p.normal_W), 0)
        << "in front of point " << p.id << " at " << p.position_m.transpose() << " n " << p.normal_W.transpose();
  }
}

// Points face open space: a camera can look at them along their normal. In the cranes' lattices the
// chord faces look along the lattice faces, across braces, and braces overhang the chords next to
// their joints, so many rays meet a brace within half a metre; elsewhere almost none do.
TEST_P(BuiltinScenarioTest, PointsFaceOpenSpace) {
  const RayCaster caster(scenario_->mesh());
  std::size_t blocked = 0;
  for (const auto& p : scenario_->interest_points()) {
    if (caster.FirstHit(Ray{p.position_m + 0.02 * p.normal_W, p.normal_W, 0.5}).hit) ++blocked;
  }
  EXPECT_LE(static_cast<double>(blocked),
            GetParam().max_blocked_fraction * static_cast<double>(scenario_->interest_points().size()));
}

// The overlap area of two coplanar triangles with unit normal n: triangle b clipped by each edge of a
// (Sutherland-Hodgman) in a 2-D frame of their plane.
double CoplanarOverlapArea(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b, const Vec3& n) {
  const Vec3 u = n.unitOrthogonal();
  const Vec3 v = n.cross(u);
  using Point = Eigen::Vector2d;
  const auto flat = [&](const std::array<Vec3, 3>& t) {
    std::vector<Point> out;
    for (const auto& p : t) out.emplace_back(p.dot(u), p.dot(v));
    return out;
  };
  const auto cross = [](const Point& p, const Point& q) { return p.x() * q.y() - p.y() * q.x(); };
  const auto area = [&](const std::vector<Point>& polygon) {
    double twice = 0.0;
    for (std::size_t i = 0; i < polygon.size(); ++i) twice += cross(polygon[i], polygon[(i + 1) % polygon.size()]);
    return 0.5 * twice;
  };
  std::vector<Point> clip = flat(a);
  if (area(clip) < 0.0) std::reverse(clip.begin(), clip.end());
  std::vector<Point> polygon = flat(b);
  for (std::size_t i = 0; i < clip.size() && !polygon.empty(); ++i) {
    const Point e0 = clip[i];
    const Point edge = clip[(i + 1) % clip.size()] - e0;
    const auto side = [&](const Point& p) { return cross(edge, p - e0); };  // > 0: inside (left)
    std::vector<Point> kept;
    for (std::size_t j = 0; j < polygon.size(); ++j) {
      const Point& p = polygon[j];
      const Point& q = polygon[(j + 1) % polygon.size()];
      if (side(p) >= 0.0) kept.push_back(p);
      if ((side(p) >= 0.0) != (side(q) >= 0.0)) kept.push_back(p + (q - p) * (side(p) / (side(p) - side(q))));
    }
    polygon = std::move(kept);
  }
  return polygon.size() < 3 ? 0.0 : std::abs(area(polygon));
}

// Solids overlap at joints but no two faces coincide: coinciding faces make which one a ray reports
// arbitrary. The ground is left out: the towers' slabs stand on the ground quad.
TEST_P(BuiltinScenarioTest, NoTwoFacesCoincide) {
  const TriangleMesh& mesh = scenario_->mesh();
  struct Flat {
    std::array<Vec3, 3> corners;
    Vec3 normal;
    Aabb bounds;
  };
  std::vector<Flat> triangles;
  for (std::uint32_t t = 0; t < mesh.TriangleCount(); ++t) {
    Flat f{{mesh.Vertex(t, 0), mesh.Vertex(t, 1), mesh.Vertex(t, 2)}, Vec3::Zero(), Aabb{}};
    if (std::all_of(f.corners.begin(), f.corners.end(), [](const Vec3& p) { return std::abs(p.z()) < 0.05; })) continue;
    f.normal = (f.corners[1] - f.corners[0]).cross(f.corners[2] - f.corners[0]).normalized();
    for (const auto& p : f.corners) f.bounds.Extend(p);
    triangles.push_back(f);
  }
  // Sweep along x: only triangles whose x ranges overlap can overlap (towers-dense has ~69,000).
  std::sort(triangles.begin(), triangles.end(),
            [](const Flat& a, const Flat& b) { return a.bounds.min_m.x() < b.bounds.min_m.x(); });
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const Flat& a = triangles[i];
    for (std::size_t j = i + 1; j < triangles.size() && triangles[j].bounds.min_m.x() <= a.bounds.max_m.x(); ++j) {
      const Flat& b = triangles[j];
      if (std::abs(a.normal.dot(b.normal)) < 1.0 - 1e-6) continue;
      if (std::abs(a.normal.dot(b.corners[0] - a.corners[0])) > 1e-3) continue;
      if ((a.bounds.max_m.array() < b.bounds.min_m.array()).any() ||
          (b.bounds.max_m.array() < a.bounds.min_m.array()).any()) {
        continue;
      }
      EXPECT_LT(CoplanarOverlapArea(a.corners, b.corners, a.normal), 1e-4)
          << "triangles at " << a.corners[0].transpose() << " and " << b.corners[0].transpose();
    }
  }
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

// gtest names hold only letters, digits and underscores: towers-dense runs as towers_dense.
INSTANTIATE_TEST_SUITE_P(All, BuiltinScenarioTest, ::testing::ValuesIn(kExpectations),
                         [](const ::testing::TestParamInfo<Expectation>& param) {
                           std::string name = param.param.name;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST(BuiltinScenariosTest, NamesListTowersFirst) {
  EXPECT_EQ(BuiltinScenarioNames(), (std::vector<std::string>{"towers", "cranes", "hangar", "towers-dense"}));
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
                         -std::numeric_limits<double>::infinity(), 1e-3, 0.49}) {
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

// towers-dense is towers at the size of CARIC's mbs mesh (67,956 triangles): the same boxes, site and
// limits, so that missions compare, and every solid closed and wound outward (each directed edge
// of its triangles met once by its reverse; the ground, the only upward faces at z = 0, left out).
TEST(BuiltinScenariosTest, TowersDenseIsCaricSizedTowers) {
  const auto dense = BuildOrDie("towers-dense");
  const auto towers = BuildOrDie("towers");
  const TriangleMesh& mesh = dense->mesh();
  EXPECT_GE(mesh.TriangleCount(), 60000u);
  EXPECT_TRUE(mesh.Validate("towers-dense").ok());
  EXPECT_TRUE(dense->boxes() == towers->boxes());
  EXPECT_TRUE(dense->vehicles() == towers->vehicles());
  EXPECT_EQ(dense->gcs_position_m(), towers->gcs_position_m());
  EXPECT_DOUBLE_EQ(dense->time_limit_s(), towers->time_limit_s());
  EXPECT_DOUBLE_EQ(dense->r_des_mm_per_px(), towers->r_des_mm_per_px());
  EXPECT_TRUE(dense->spec().camera == towers->spec().camera);
  EXPECT_TRUE(dense->spec().gimbal == towers->spec().gimbal);
  EXPECT_TRUE(dense->spec().explorer == towers->spec().explorer);
  EXPECT_TRUE(dense->spec().photographer == towers->spec().photographer);
  // The ground is the towers' ground: the same last two triangles.
  const TriangleMesh& plain = towers->mesh();
  for (int k = 1; k <= 2; ++k) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(mesh.Vertex(static_cast<std::uint32_t>(mesh.TriangleCount() - k), c),
                plain.Vertex(static_cast<std::uint32_t>(plain.TriangleCount() - k), c));
    }
  }

  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed_edges;
  std::size_t ground = 0;
  for (std::uint32_t t = 0; t < mesh.TriangleCount(); ++t) {
    const Vec3 a = mesh.Vertex(t, 0);
    const Vec3 b = mesh.Vertex(t, 1);
    const Vec3 c = mesh.Vertex(t, 2);
    if (a.z() == 0.0 && b.z() == 0.0 && c.z() == 0.0 && (b - a).cross(c - a).z() > 0.0) {
      ++ground;
      continue;
    }
    ASSERT_GT((b - a).cross(c - a).norm(), 0.0) << "degenerate triangle " << t;
    // Every solid vertex inside a box: the detail keeps within the towers' box margins.
    for (const Vec3& p : {a, b, c}) {
      bool in_a_box = false;
      for (const auto& box : dense->boxes()) in_a_box = in_a_box || box.Contains(p);
      ASSERT_TRUE(in_a_box) << "vertex at " << p.transpose();
    }
    const auto& tri = mesh.triangles[t];
    for (std::size_t i = 0; i < 3; ++i) ++directed_edges[{tri[i], tri[(i + 1) % 3]}];
  }
  EXPECT_EQ(ground, 2u);
  for (const auto& [edge, count] : directed_edges) {
    ASSERT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second;
    const auto reverse = directed_edges.find({edge.second, edge.first});
    ASSERT_TRUE(reverse != directed_edges.end()) << "open edge " << edge.first << "-" << edge.second;
  }
}

}  // namespace
}  // namespace si
