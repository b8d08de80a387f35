// `random:<seed>` (scenario/builtin/random_structure.cpp): the built-ins' sanity rules on a range of
// seeds, the shares of seeds with what makes CARIC's sites hard (issue 25 §2, scenario/site_measures.h),
// determinism, variety, and the seed's checks.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "scenario/builtin/builtin.h"
#include "scenario/site_measures.h"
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

// A body at p touches no structure, and it can fly out: open sky above, or a side exit at least 4 m
// wide (three parallel lanes 2 m apart, in one of 24 headings) at 1 m and 3.5 m height, 25 m long,
// with open sky at its end.
bool OpenSkyAbove(const RayCaster& caster, const Vec3& p) {
  for (const double dx : {-0.7, 0.0, 0.7}) {
    if (caster.Occluded(Segment{p + Vec3(dx, 0, 0.3), p + Vec3(dx, 0, 300.0)})) return false;
  }
  return true;
}

bool CanFlyOut(const RayCaster& caster, const Vec3& p) {
  if (caster.Occluded(Segment{p + Vec3(0, 0, 0.3), p + Vec3(0, 0, 4.0)})) return false;
  if (OpenSkyAbove(caster, p)) return true;
  for (int heading = 0; heading < 24; ++heading) {  // the site may be turned by any yaw
    const double angle = heading * kPi / 12.0;
    const Vec3 dir(std::cos(angle), std::sin(angle), 0.0);
    const Vec3 across = Vec3::UnitZ().cross(dir);
    bool clear = OpenSkyAbove(caster, p + 25.0 * dir);
    for (const double lane : {-2.0, 0.0, 2.0}) {
      for (const double z : {1.0, 3.5}) {
        const Vec3 a = p + lane * across + Vec3(0, 0, z);
        clear = clear && !caster.Occluded(Segment{a, a + 25.0 * dir});
      }
    }
    if (clear) return true;
  }
  return false;
}

class RandomStructureTest : public ::testing::TestWithParam<int> {};

TEST_P(RandomStructureTest, FollowsTheBuiltinsRules) {
  const std::string name = "random:" + std::to_string(GetParam());
  ASSERT_TRUE(IsBuiltinScenario(name));
  const auto scenario = Build(name);
  EXPECT_EQ(scenario->name(), name);
  EXPECT_GE(scenario->boxes().size(), 1u);
  EXPECT_LE(scenario->boxes().size(), 12u);
  EXPECT_GT(scenario->interest_points().size(), 300u);
  EXPECT_GE(scenario->time_limit_s(), 120.0);
  EXPECT_LE(scenario->time_limit_s(), 300.0);
  EXPECT_LT(scenario->mesh().TriangleCount(), 150000u);
  const RayCaster caster(scenario->mesh());
  for (const auto& p : scenario->interest_points()) {
    const auto distance = caster.ClosestDistance(p.position_m, 0.1);
    ASSERT_TRUE(distance.has_value() && *distance <= 0.01) << name << " point " << p.id;
    bool in_a_box = false;
    for (const auto& box : scenario->boxes()) in_a_box = in_a_box || box.Contains(p.position_m);
    ASSERT_TRUE(in_a_box) << name << " point " << p.id;
  }
  // Spawns and GCS on the ground, clear of the structure (ground triangles do not count), bodies
  // apart, each with a way out.
  const Vec3 gcs = scenario->gcs_position_m();
  EXPECT_DOUBLE_EQ(gcs.z(), 0.1);
  EXPECT_FALSE(caster.Overlaps(VerticalCylinder{gcs, 1.0, 0.5})) << name;
  const auto& vehicles = scenario->vehicles();
  ASSERT_EQ(vehicles.size(), 5u);
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    const Vec3 p = vehicles[i].position_m;
    EXPECT_DOUBLE_EQ(p.z(), 0.1);
    EXPECT_FALSE(caster.Overlaps(VerticalCylinder{p, 0.63 + 0.3, 0.16 + 0.3})) << name << " " << vehicles[i].name;
    EXPECT_TRUE(CanFlyOut(caster, p)) << name << " " << vehicles[i].name;
    for (std::size_t j = i + 1; j < vehicles.size(); ++j) {
      EXPECT_GE((p - vehicles[j].position_m).head<2>().norm(), 2 * 0.63 + 0.03) << name;  // bodies apart
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomStructureTest, ::testing::Range(0, 31));

// Issue 25 §2: over random:1..30 the sites have what makes CARIC's hard, each in a share of seeds.
TEST(RandomStructure, SeedsOneToThirtyHaveWhatMakesCaricSitesHard) {
  int close_spawns = 0, under_box = 0, cluttered = 0, big = 0, overlapping = 0, far_turned = 0, heavy = 0;
  std::vector<double> hidden;
  double slowest_s = 0.0;
  for (int seed = 1; seed <= 30; ++seed) {
    const auto start = std::chrono::steady_clock::now();
    const auto scenario = Build("random:" + std::to_string(seed));
    slowest_s = std::max(slowest_s, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    const SiteMeasures m = MeasureSite(*scenario);
    EXPECT_GE(m.closest_spawns_m, 2 * 0.63 + 0.03) << seed;
    EXPECT_LT(m.triangles, 150000u) << seed;
    close_spawns += m.closest_spawns_m <= 1.5 ? 1 : 0;
    under_box += m.spawns_or_gcs_under_box > 0 ? 1 : 0;
    cluttered += m.surface_outside_boxes_share >= 0.10 && m.line_of_sight_blocked ? 1 : 0;
    big += m.box_area_per_s_m2 >= 10.0 ? 1 : 0;
    overlapping += m.boxes_overlap ? 1 : 0;
    const double yaw = scenario->boxes().front().Yaw();
    const bool turned = std::abs(std::remainder(yaw, kPi / 2)) > 0.01;
    far_turned += m.centre_distance_m >= 250.0 && turned ? 1 : 0;
    heavy += m.triangles >= 20000 ? 1 : 0;
    hidden.push_back(m.hidden_faces_share);
    std::printf(
        "random:%-2d closest %5.2f m, under box %d/%d, outside %4.1f%%, blocked %d, hidden %4.1f%%, "
        "%6zu triangles, %5.1f m2/s, overlap %d, centre %5.0f m\n",
        seed, m.closest_spawns_m, m.spawns_or_gcs_under_box, m.spawns_and_gcs, 100.0 * m.surface_outside_boxes_share,
        m.line_of_sight_blocked ? 1 : 0, 100.0 * m.hidden_faces_share, m.triangles, m.box_area_per_s_m2,
        m.boxes_overlap ? 1 : 0, m.centre_distance_m);
  }
  std::sort(hidden.begin(), hidden.end());
  const double median = 0.5 * (hidden[14] + hidden[15]);
  std::printf(
      "close %d, under box %d, cluttered %d, big %d, overlapping %d, far and turned %d, heavy %d of 30; "
      "median hidden %.1f%%; slowest build %.2f s\n",
      close_spawns, under_box, cluttered, big, overlapping, far_turned, heavy, 100.0 * median, slowest_s);
  EXPECT_GE(close_spawns, 10);
  EXPECT_GE(under_box, 10);
  EXPECT_GE(cluttered, 10);
  EXPECT_GE(median, 0.55);
  EXPECT_GE(big, 8);
  EXPECT_GE(overlapping, 8);
  EXPECT_GE(far_turned, 6);
  EXPECT_GE(heavy, 8);
}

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
