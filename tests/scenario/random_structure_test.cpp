// `random:<seed>` (scenario/builtin/random_structure.cpp): the built-ins' sanity rules on a range of
// seeds, determinism, variety, and the seed's checks.

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "scenario/builtin/builtin.h"
#include "world/ray_caster.h"

namespace si {
namespace {

std::shared_ptr<const Scenario> Build(const std::string& name) {
  auto spec = MakeBuiltinScenario(name);
  EXPECT_TRUE(spec.ok()) << spec.error().message;
  auto scenario = Scenario::Build(std::move(spec).value());
  EXPECT_TRUE(scenario.ok()) << scenario.error().message;
  return *scenario;
}

class RandomStructureTest : public ::testing::TestWithParam<int> {};

TEST_P(RandomStructureTest, FollowsTheBuiltinsRules) {
  const std::string name = "random:" + std::to_string(GetParam());
  ASSERT_TRUE(IsBuiltinScenario(name));
  const auto scenario = Build(name);
  EXPECT_EQ(scenario->name(), name);
  EXPECT_GE(scenario->boxes().size(), 1u);
  EXPECT_LE(scenario->boxes().size(), 6u);
  EXPECT_GT(scenario->interest_points().size(), 300u);
  EXPECT_DOUBLE_EQ(scenario->time_limit_s(), 300.0);
  const RayCaster caster(scenario->mesh());
  for (const auto& p : scenario->interest_points()) {
    const auto distance = caster.ClosestDistance(p.position_m, 0.1);
    ASSERT_TRUE(distance.has_value() && *distance <= 0.01) << name << " point " << p.id;
    bool in_a_box = false;
    for (const auto& box : scenario->boxes()) in_a_box = in_a_box || box.Contains(p.position_m);
    ASSERT_TRUE(in_a_box) << name << " point " << p.id;
  }
  // Spawns and GCS well clear of the structure (ground triangles do not count), in sight of each other.
  const Vec3 gcs = scenario->gcs_position_m();
  const Vec3 raise(0.0, 0.0, 0.2);
  EXPECT_FALSE(caster.Overlaps(VerticalCylinder{gcs, 20.0, 20.0})) << name;
  for (const auto& v : scenario->vehicles()) {
    EXPECT_FALSE(caster.Overlaps(VerticalCylinder{v.position_m, 20.0, 20.0})) << name << " " << v.name;
    EXPECT_FALSE(caster.Occluded(Segment{gcs + raise, v.position_m + raise})) << name << " " << v.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomStructureTest, ::testing::Range(0, 12));

TEST(RandomStructure, TheSameSeedGivesTheSameScenarioAndSeedsDiffer) {
  const auto a = Build("random:7");
  const auto b = Build("random:7");
  ASSERT_EQ(a->mesh().TriangleCount(), b->mesh().TriangleCount());
  for (std::uint32_t t = 0; t < a->mesh().TriangleCount(); ++t) {
    for (int k = 0; k < 3; ++k) ASSERT_EQ(a->mesh().Vertex(t, k), b->mesh().Vertex(t, k));
  }
  ASSERT_EQ(a->interest_points().size(), b->interest_points().size());
  std::set<std::size_t> sizes;
  for (int seed = 0; seed < 12; ++seed) sizes.insert(Build("random:" + std::to_string(seed))->mesh().TriangleCount());
  EXPECT_GE(sizes.size(), 6u);  // not one structure with a new name
}

TEST(RandomStructure, ASeedThatIsNotAWholeNumberIsRefusedByName) {
  for (const std::string bad : {"random:", "random:x", "random:-1", "random:1.5", "random:18446744073709551616"}) {
    const auto spec = MakeBuiltinScenario(bad);
    ASSERT_FALSE(spec.ok()) << bad;
    EXPECT_NE(spec.error().message.find(bad), std::string::npos) << spec.error().message;
  }
  EXPECT_TRUE(MakeBuiltinScenario("random:18446744073709551615").ok());
}

}  // namespace
}  // namespace si
