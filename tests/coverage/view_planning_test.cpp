// The coverage strategy's view planning against hand-worked cases and a brute-force greedy: the field
// of view test, the camera frame at the gimbal limit, the surface and its normals on an analytic wall,
// and the lazy greedy set cover against the plain one.

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <random>

#include "coverage/coverage_map.h"
#include "coverage/view_planning.h"

namespace si::coverage {
namespace {

SurfaceVoxel At(const Vec3& c, const Vec3& n) { return SurfaceVoxel{{0, 0, 0}, c, n.normalized()}; }

TEST(CoverageViews, InViewChecksDepthFieldOfViewAndIncidence) {
  ViewParams p;  // 1.5-8.8 m, half fields 34 x 24 deg, incidence up to 65 deg
  const ViewFrame f = MakeViewFrame(Vec3::UnitX(), p.max_pitch_rad);
  EXPECT_TRUE(InView(Vec3::Zero(), f, At(Vec3(5, 0, 0), Vec3(-1, 0, 0)), p));
  EXPECT_TRUE(InView(Vec3::Zero(), f, At(Vec3(5, 3, 0), Vec3(-1, 0, 0)), p));    // 31 deg off axis
  EXPECT_FALSE(InView(Vec3::Zero(), f, At(Vec3(5, 3.6, 0), Vec3(-1, 0, 0)), p));  // 35.8 deg
  EXPECT_TRUE(InView(Vec3::Zero(), f, At(Vec3(5, 0, 2.1), Vec3(-1, 0, 0)), p));   // 22.8 deg up
  EXPECT_FALSE(InView(Vec3::Zero(), f, At(Vec3(5, 0, 2.4), Vec3(-1, 0, 0)), p));  // 25.6 deg up
  EXPECT_FALSE(InView(Vec3::Zero(), f, At(Vec3(9, 0, 0), Vec3(-1, 0, 0)), p));    // beyond 8.8 m
  EXPECT_FALSE(InView(Vec3::Zero(), f, At(Vec3(1, 0, 0), Vec3(-1, 0, 0)), p));    // nearer than 1.5 m
  EXPECT_FALSE(InView(Vec3::Zero(), f, At(Vec3(-5, 0, 0), Vec3(1, 0, 0)), p));    // behind
  EXPECT_FALSE(InView(Vec3::Zero(), f, At(Vec3(5, 0, 0), Vec3(0, 1, 0)), p));     // seen edge-on (90 deg)
  EXPECT_TRUE(InView(Vec3::Zero(), f, At(Vec3(5, 0, 0), Vec3(-1, 2, 0)), p));     // 63.4 deg
  EXPECT_FALSE(InView(Vec3::Zero(), f, At(Vec3(5, 0, 0), Vec3(-1, 2.3, 0)), p));  // 66.5 deg
}

TEST(CoverageViews, AViewStraightDownIsTiltedToTheGimbalLimit) {
  const double limit = DegToRad(80.0);
  const ViewFrame f = MakeViewFrame(Vec3(0, 0, -1), limit);
  EXPECT_NEAR(std::asin(-f.forward.z()), limit, 1e-12);
  EXPECT_NEAR(f.forward.dot(f.left), 0.0, 1e-12);
  EXPECT_NEAR(f.forward.dot(f.up), 0.0, 1e-12);
  EXPECT_GT(f.up.z(), 0.0);  // the image's up is the world's up side
  const ViewFrame level = MakeViewFrame(Vec3(0, 2, 0), limit);
  EXPECT_NEAR((level.forward - Vec3::UnitY()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((level.left - Vec3(-1, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((level.up - Vec3::UnitZ()).norm(), 0.0, 1e-12);
}

// A wall x = 20 m, 10 m wide and 10 m high, inside one box, scanned from x = 5.
struct ScannedWall {
  CoverageConfig config;
  std::vector<OrientedBox> boxes = {OrientedBox{Vec3(20.5, 0, 8), Vec3(3, 12, 12), Mat3::Identity()}};
  CoverageMap map{config, boxes};
  std::vector<SurfaceVoxel> surface;
  ScannedWall() {
    std::vector<Vec3> wall;
    for (double y = -4.9; y <= 4.9; y += 0.25) {
      for (double z = 3.1; z <= 12.9; z += 0.25) wall.emplace_back(20.2, y, z);
    }
    const Vec3 sensor(5, 0, 8);
    map.InsertScan(wall, sensor, sensor, {}, nullptr);
    surface = ExtractSurface(map, boxes);
  }
};

// The scanned wall: every wall voxel with a seen neighbour is surface with the normal -x exactly, and the chosen views cover all of it.
TEST(CoverageViews, AFlatWallIsSurfaceFacingTheSensorAndTheViewsCoverIt) {
  const ScannedWall w;
  const CoverageMap& map = w.map;
  const std::vector<SurfaceVoxel>& surface = w.surface;
  ASSERT_GT(surface.size(), 50u);
  for (const SurfaceVoxel& s : surface) {
    EXPECT_NEAR((s.normal - Vec3(-1, 0, 0)).norm(), 0.0, 1e-9);
    EXPECT_NEAR(s.center_m.x(), 20.5, 1e-9);  // the 1 m voxel [20, 21)
  }
  ViewParams p;
  const std::vector<View> candidates = CandidateViews(map, surface, p);
  ASSERT_FALSE(candidates.empty());
  for (const View& v : candidates) {
    EXPECT_NEAR(v.position_m.x(), 20.0 - p.standoff_m, 1e-9);  // in front of the face, at the stand-off
    EXPECT_TRUE(map.Flyable(map.voxels().IndexOf(v.position_m)));
  }
  const std::vector<int> chosen = GreedyCover(candidates, static_cast<int>(surface.size()), 1);
  std::vector<char> covered(surface.size(), 0);
  for (const int c : chosen) {
    for (const int j : candidates[static_cast<std::size_t>(c)].covers) covered[static_cast<std::size_t>(j)] = 1;
  }
  std::size_t n = 0;
  for (const char c : covered) n += c != 0 ? 1 : 0;
  EXPECT_EQ(n, surface.size());
  EXPECT_LT(chosen.size(), candidates.size());  // a cover, not every candidate
}

TEST(CoverageViews, GreedyCoverByHand) {
  std::vector<View> c(5);
  c[0].covers = {0, 1, 2, 3};
  c[1].covers = {3, 4};
  c[2].covers = {4, 5, 6};
  c[3].covers = {0, 6};
  c[4].covers = {7};
  // A first (4 new), then C (3 new); B, D and E add at most one each, under the minimum of 2.
  EXPECT_EQ(GreedyCover(c, 8, 2), (std::vector<int>{0, 2}));
  EXPECT_EQ(GreedyCover(c, 8, 1), (std::vector<int>{0, 2, 4}));
}

// The plain greedy: every round, every candidate's gain; the largest, ties to the lower index.
std::vector<int> PlainGreedy(const std::vector<View>& c, int elements, int min_gain) {
  std::vector<char> covered(static_cast<std::size_t>(elements), 0);
  std::vector<int> chosen;
  for (;;) {
    int best = -1;
    int best_gain = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      int gain = 0;
      for (const int j : c[i].covers) gain += covered[static_cast<std::size_t>(j)] == 0 ? 1 : 0;
      if (gain > best_gain) {
        best_gain = gain;
        best = static_cast<int>(i);
      }
    }
    if (best < 0 || best_gain < min_gain) return chosen;
    chosen.push_back(best);
    for (const int j : c[static_cast<std::size_t>(best)].covers) covered[static_cast<std::size_t>(j)] = 1;
  }
}

TEST(CoverageViews, LazyGreedyChoosesExactlyAsThePlainGreedy) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const int elements = 5 + static_cast<int>(rng() % 40);
    std::vector<View> c(1 + rng() % 25);
    for (View& v : c) {
      for (int j = 0; j < elements; ++j) {
        if (rng() % 4 == 0) v.covers.push_back(j);
      }
    }
    const int min_gain = 1 + static_cast<int>(rng() % 3);
    EXPECT_EQ(GreedyCover(c, elements, min_gain), PlainGreedy(c, elements, min_gain)) << "trial " << trial;
  }
}

TEST(CoverageViews, SurfaceSeenByPlannedViewsIsWhatTheirCandidatesCover) {
  const ScannedWall w;
  const CoverageMap& map = w.map;
  const std::vector<SurfaceVoxel>& surface = w.surface;
  ViewParams p;
  const std::vector<View> candidates = CandidateViews(map, surface, p);
  ASSERT_GE(candidates.size(), 2u);
  // One planned view sees exactly what it covers as a candidate; none sees nothing.
  const View& v = candidates.front();
  const std::vector<std::pair<Vec3, Vec3>> one = {{v.position_m, v.target_m}};
  const std::vector<char> seen = SeenByAny(map, surface, one, p);
  std::vector<int> seen_indices;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    if (seen[i] != 0) seen_indices.push_back(static_cast<int>(i));
  }
  EXPECT_EQ(seen_indices, v.covers);
  EXPECT_LT(seen_indices.size(), surface.size());  // not the whole wall from one view
  const std::vector<char> none = SeenByAny(map, surface, {}, p);
  EXPECT_EQ(std::count(none.begin(), none.end(), 1), 0);
  // A view turned away from the wall sees none of it.
  const std::vector<std::pair<Vec3, Vec3>> away = {{v.position_m, v.position_m - Vec3(5, 0, 0)}};
  const std::vector<char> behind = SeenByAny(map, surface, away, p);
  EXPECT_EQ(std::count(behind.begin(), behind.end(), 1), 0);
}

// A post 5.5 m in front of the wall's middle (x = 14.5, |y| < 0.5), mapped with it: the stand-offs
// along the normal of the wall voxel behind it lie beside the post, so it has a view only from a
// direction tilted off the normal (here about the vertical), within the incidence limit.
TEST(CoverageViews, ASurfaceBehindAPostIsViewedFromATiltedDirection) {
  CoverageConfig config;
  const std::vector<OrientedBox> boxes = {OrientedBox{Vec3(20.5, 0, 8), Vec3(3, 12, 12), Mat3::Identity()}};
  CoverageMap map{config, boxes};
  std::vector<Vec3> scan;
  for (double y = -4.9; y <= 4.9; y += 0.25) {
    for (double z = 3.1; z <= 12.9; z += 0.25) scan.emplace_back(20.2, y, z);
  }
  for (double z = 3.1; z <= 12.9; z += 0.25) scan.emplace_back(14.5, 0.2, z);
  const Vec3 sensor(5, 6, 8);  // off to the side: the wall behind the post is seen past it
  map.InsertScan(scan, sensor, sensor, {}, nullptr);
  std::vector<SurfaceVoxel> behind;
  for (const SurfaceVoxel& s : ExtractSurface(map, boxes)) {
    if (s.voxel == map.voxels().IndexOf(Vec3(20.5, 0.5, 8.5))) behind.push_back(s);
  }
  ASSERT_EQ(behind.size(), 1u);
  ASSERT_NEAR((behind[0].normal - Vec3(-1, 0, 0)).norm(), 0.0, 1e-9);
  ViewParams p;
  EXPECT_TRUE(CandidateViews(map, behind, p).empty());  // along the normal only: beside the post
  p.tilt_rad = {DegToRad(27.5), DegToRad(55.0)};
  const std::vector<View> tilted = CandidateViews(map, behind, p);
  ASSERT_EQ(tilted.size(), 1u);
  const Vec3 dir = (tilted[0].position_m - tilted[0].target_m).normalized();
  EXPECT_LE(std::acos(std::clamp(dir.dot(behind[0].normal), -1.0, 1.0)), DegToRad(55.0) + 1e-9);
  EXPECT_GT(std::acos(std::clamp(dir.dot(behind[0].normal), -1.0, 1.0)), DegToRad(27.5) - 1e-9);
  EXPECT_TRUE(map.Flyable(map.voxels().IndexOf(tilted[0].position_m)));
  EXPECT_TRUE(map.SegmentClearOfOccupied(tilted[0].position_m, tilted[0].target_m));
  EXPECT_EQ(tilted[0].covers.size(), 1u);
}

}  // namespace
}  // namespace si::coverage
