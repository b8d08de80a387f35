#include "sim/scoring.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace si::sim {
namespace {

// Camera numbers of docs/caric-rules.md §6: f = 0.016 m, c = 4.35e-6 m, τ = 0.001 s.
// A frontal surface at depth d is seen at c·d/(f·0.001) = 0.271875·d mm per pixel.
constexpr double kMmPerPxPerMetre = 4.35e-6 / (0.016 * 0.001);  // 0.271875
// One pixel of shift over the exposure: c/(f·τ) = 0.271875 (m/s per metre of depth, or rad/s).
constexpr double kOnePixelRate = 4.35e-6 / (0.016 * 0.001);

// A square quad in the plane x = x_m, y and z within ±half_m of (y0, z0), as two triangles.
void AddQuadX(TriangleMesh& mesh, double x_m, double y0_m, double z0_m, double half_m) {
  const Vec3 a(x_m, y0_m - half_m, z0_m - half_m);
  const Vec3 b(x_m, y0_m + half_m, z0_m - half_m);
  const Vec3 c(x_m, y0_m + half_m, z0_m + half_m);
  const Vec3 d(x_m, y0_m - half_m, z0_m + half_m);
  mesh.AddTriangle(a, b, c);
  mesh.AddTriangle(a, c, d);
}

ScenarioSpec BaseSpec(double r_des_mm_per_px) {
  ScenarioSpec spec;
  spec.name = "scoring";
  spec.boxes.push_back(OrientedBox{});
  spec.vehicles.push_back({"jurong", Role::kExplorer, Vec3(0, 0, 0.1), 0.0});
  spec.time_limit_s = 100;
  spec.r_des_mm_per_px = r_des_mm_per_px;
  return spec;
}

// A large wall in the plane x = 10 facing −x; `points` are given as (y, z) on it, normal −x.
ScenarioSpec WallSpec(const std::vector<std::pair<double, double>>& points, double r_des_mm_per_px = 2.0) {
  ScenarioSpec spec = BaseSpec(r_des_mm_per_px);
  AddQuadX(spec.mesh, 10.0, 0.0, 0.0, 40.0);
  for (const auto& [y, z] : points) {
    spec.interest_points.push_back(
        {static_cast<std::uint32_t>(spec.interest_points.size()), Vec3(10.0, y, z), -Vec3::UnitX()});
  }
  return spec;
}

// A built scenario with its caster and scorer (not movable: returned by guaranteed elision).
struct World {
  explicit World(ScenarioSpec spec)
      : scenario(Scenario::Build(std::move(spec)).value()), caster(scenario->mesh()), scorer(*scenario, caster) {}
  std::shared_ptr<const Scenario> scenario;
  RayCaster caster;
  CaptureScorer scorer;
};

// A camera at `position_m` looking along +x, image-left +y, image-up +z, at rest.
CameraPose LookingAlongX(const Vec3& position_m) {
  CameraPose pose;
  pose.position_W_m = position_m;
  return pose;
}

std::vector<PointScore> Capture(const World& world, const CameraPose& pose) {
  std::vector<PointScore> out;
  world.scorer.Score(pose, out);
  return out;
}

bool Contains(const std::vector<PointScore>& scores, std::uint32_t index) {
  return std::any_of(scores.begin(), scores.end(), [&](const PointScore& s) { return s.index == index; });
}

// -----------------------------------------------------------------------------------------------
// Visibility radius

TEST(ScoringRadiusTest, MatchesThePublishedRadiusPerScenario) {
  // f/c = 3678.16; l = 3.67816·r_des m; R_vis = l·sqrt(1/cos²40° + tan²30°) + 5 = 5.2501·r_des + 5:
  // mbs (2.0) 15.50 m, hangar (1.0) 10.25 m, crane (1.5) 12.875 m.
  for (const auto& [r_des, radius] : {std::pair{2.0, 15.50}, {1.0, 10.25}, {1.5, 12.875}}) {
    const World world(WallSpec({{0, 0}}, r_des));
    EXPECT_NEAR(world.scorer.VisibilityRadius_m(), radius, 0.01) << "r_des " << r_des;
  }
}

TEST(ScoringRadiusTest, PointsBeyondTheRadiusScoreZero) {
  // R_vis = 15.50 m on r_des 2. At 15.4 m a frontal point has q_res = 2/(0.271875·15.4) = 0.478 ≥ 0.2.
  const World world(WallSpec({{0, 0}}));
  const double radius_m = world.scorer.VisibilityRadius_m();
  const CameraPose inside = LookingAlongX(Vec3(10.0 - (radius_m - 0.05), 0, 0));
  const CameraPose outside = LookingAlongX(Vec3(10.0 - (radius_m + 0.05), 0, 0));
  EXPECT_TRUE(Contains(Capture(world, inside), 0));
  EXPECT_GT(world.scorer.ScorePointIgnoringOcclusion(inside, 0).score, 0.2);
  EXPECT_TRUE(Capture(world, outside).empty());
  const PointScore far = world.scorer.ScorePointIgnoringOcclusion(outside, 0);
  EXPECT_EQ(far.score, 0.0);
  EXPECT_EQ(far.q_res, 0.0);
  EXPECT_EQ(far.q_blur, 0.0);
}

// -----------------------------------------------------------------------------------------------
// Resolution

TEST(ScoringResolutionTest, FrontalSurfaceAtFiveMetresScoresOne) {
  // 0.271875·5 = 1.36 mm/px ≤ 2: q_res = 1; at rest q_blur = 1.
  const World world(WallSpec({{0, 0}}));
  const CameraPose pose = LookingAlongX(Vec3(5, 0, 0));
  const PointScore s = world.scorer.ScorePointIgnoringOcclusion(pose, 0);
  EXPECT_DOUBLE_EQ(s.q_res, 1.0);
  EXPECT_DOUBLE_EQ(s.q_blur, 1.0);
  EXPECT_DOUBLE_EQ(s.score, 1.0);
  const auto captured = Capture(world, pose);
  ASSERT_EQ(captured.size(), 1u);
  EXPECT_EQ(captured[0].index, 0u);
  EXPECT_DOUBLE_EQ(captured[0].score, 1.0);
}

TEST(ScoringResolutionTest, FrontalSurfaceAtTenMetres) {
  // 0.271875·10 = 2.71875 mm/px: q_res = 2/2.71875 = 0.735632.
  const World world(WallSpec({{0, 0}}));
  const PointScore s = world.scorer.ScorePointIgnoringOcclusion(LookingAlongX(Vec3(0, 0, 0)), 0);
  EXPECT_NEAR(s.q_res, 0.7355, 1e-3);
  EXPECT_NEAR(s.q_res, 2.0 / 2.71875, 1e-9);
  EXPECT_DOUBLE_EQ(s.q_blur, 1.0);
  EXPECT_NEAR(s.score, 2.0 / 2.71875, 1e-9);
}

TEST(ScoringResolutionTest, FrontalMillimetresPerPixelGrowAsZeroPointTwoSevenOneNineTimesDepth) {
  // Beyond l = 7.356 m, q_res = r_des / mm_per_px, so r_des / q_res recovers 0.271875·d.
  const World world(WallSpec({{0, 0}}));
  for (const double depth_m : {8.0, 10.0, 12.0, 15.0}) {
    const PointScore s = world.scorer.ScorePointIgnoringOcclusion(LookingAlongX(Vec3(10.0 - depth_m, 0, 0)), 0);
    EXPECT_NEAR(2.0 / s.q_res, kMmPerPxPerMetre * depth_m, 1e-9) << "depth " << depth_m;
    EXPECT_NEAR(2.0 / s.q_res, 0.2719 * depth_m, 1e-3 * depth_m);
  }
}

TEST(ScoringResolutionTest, ObliqueSurfaceFollowsTheUnnormalisedFormula) {
  // Point on the axis at depth d = 5, normal at 60° to the view axis.
  // Tilted horizontally, n = (−cos60°, sin60°, 0) = (−0.5, 0.866, 0) in the camera frame:
  //   d_x = (0, 0, −0.5): a± = (5, 0, ∓0.00025), |Δ(f·z/x)| = f·0.0005/5,
  //     vertical = c·5/(f·0.0005) = 2·0.271875·5 = 2.71875 mm/px.
  //   d_y = (−0.866, −0.5, 0): b± = (5 ∓ e, ∓0.00025, 0), e = 0.000433, |Δ(f·y/x)| = f·0.0005·5/(25 − e²),
  //     horizontal = 2.71875·(1 − e²/25) ≈ 2.71875 − 2e−8 mm/px.
  //   q_res = 2 / 2.71875 = 0.735632 (a frontal surface at 5 m scores 1).
  // Tilted vertically, n = (−0.5, 0, 0.866): the two directions swap roles, same q_res.
  ScenarioSpec spec = BaseSpec(2.0);
  AddQuadX(spec.mesh, 10.0, 0.0, 0.0, 40.0);
  const double c60 = std::cos(DegToRad(60.0));
  const double s60 = std::sin(DegToRad(60.0));
  spec.interest_points.push_back({0, Vec3(10, 0, 0), Vec3(-c60, s60, 0)});
  spec.interest_points.push_back({1, Vec3(10, 0, 0), Vec3(-c60, 0, s60)});
  const World world(std::move(spec));
  const CameraPose pose = LookingAlongX(Vec3(5, 0, 0));
  for (std::uint32_t i = 0; i < 2; ++i) {
    const PointScore s = world.scorer.ScorePointIgnoringOcclusion(pose, i);
    EXPECT_NEAR(s.q_res, 2.0 / 2.71875, 1e-9) << "point " << i;
    EXPECT_DOUBLE_EQ(s.q_blur, 1.0);
  }
}

TEST(ScoringResolutionTest, EdgeOnSurfaceScoresZero) {
  // Normal along the camera y axis: d_x = (0, 0, 0), so a+ = a− and the vertical denominator is 0.
  // Normal along the camera z axis: d_x = (−1, 0, 0), a± = (5 ∓ 0.0005, 0, 0) both at image z = 0: again 0.
  // A zero denominator gives q_res = 0 (and the score 0), while q_blur is still computed.
  ScenarioSpec spec = BaseSpec(2.0);
  AddQuadX(spec.mesh, 10.0, 0.0, 0.0, 40.0);
  spec.interest_points.push_back({0, Vec3(10, 0, 0), Vec3::UnitY()});
  spec.interest_points.push_back({1, Vec3(10, 0, 0), Vec3::UnitZ()});
  const World world(std::move(spec));
  const CameraPose pose = LookingAlongX(Vec3(5, 0, 0));
  for (std::uint32_t i = 0; i < 2; ++i) {
    const PointScore s = world.scorer.ScorePointIgnoringOcclusion(pose, i);
    EXPECT_EQ(s.q_res, 0.0) << i;
    EXPECT_EQ(s.score, 0.0) << i;
    EXPECT_DOUBLE_EQ(s.q_blur, 1.0) << i;
  }
  EXPECT_TRUE(Capture(world, pose).empty());
}

TEST(ScoringResolutionTest, ResolutionProbeBehindTheImagePlaneScoresZero) {
  // A point 0.3 mm in front of the camera with normal (−0.6, 0, 0.8): d_x = (−0.8, 0, −0.6), so
  // a+.x = 0.0003 − 0.0005·0.8 = −0.0001 < 0: the point is skipped (q_res 0).
  ScenarioSpec spec = BaseSpec(2.0);
  AddQuadX(spec.mesh, 10.0, 0.0, 0.0, 40.0);
  spec.interest_points.push_back({0, Vec3(10, 0, 0), Vec3(-0.6, 0, 0.8)});
  const World world(std::move(spec));
  const PointScore s = world.scorer.ScorePointIgnoringOcclusion(LookingAlongX(Vec3(10.0 - 0.0003, 0, 0)), 0);
  EXPECT_EQ(s.q_res, 0.0);
  EXPECT_EQ(s.score, 0.0);
}

TEST(ScoringResolutionTest, NoBackFaceTest) {
  // The same point with its normal flipped away from the camera scores the same (|Δ| is symmetric).
  ScenarioSpec spec = BaseSpec(2.0);
  AddQuadX(spec.mesh, 10.0, 0.0, 0.0, 40.0);
  spec.interest_points.push_back({0, Vec3(10, 0, 0), -Vec3::UnitX()});
  spec.interest_points.push_back({1, Vec3(10, 0, 0), Vec3::UnitX()});
  const World world(std::move(spec));
  const auto captured = Capture(world, LookingAlongX(Vec3(0, 0, 0)));
  ASSERT_EQ(captured.size(), 2u);
  EXPECT_NEAR(captured[0].score, 2.0 / 2.71875, 1e-9);
  EXPECT_DOUBLE_EQ(captured[1].score, captured[0].score);
}

// -----------------------------------------------------------------------------------------------
// Field of view

TEST(ScoringFieldOfViewTest, HorizontalAndVerticalLimitsAndBehind) {
  // Depth 5 from the camera: y = 5·tan(39°) is inside the ±40° HFOV, 5·tan(41°) outside; z likewise
  // for ±30° at 29° / 31°.
  const auto at = [](double deg) { return 5.0 * std::tan(DegToRad(deg)); };
  const World world(WallSpec({{at(39), 0},
                              {at(41), 0},
                              {-at(39), 0},
                              {-at(41), 0},  //
                              {0, at(29)},
                              {0, at(31)},
                              {0, -at(29)},
                              {0, -at(31)}}));
  const CameraPose pose = LookingAlongX(Vec3(5, 0, 0));
  const auto captured = Capture(world, pose);
  for (const std::uint32_t inside : {0u, 2u, 4u, 6u}) {
    EXPECT_TRUE(Contains(captured, inside)) << inside;
    EXPECT_GT(world.scorer.ScorePointIgnoringOcclusion(pose, inside).score, 0.2) << inside;
  }
  for (const std::uint32_t outside : {1u, 3u, 5u, 7u}) {
    EXPECT_FALSE(Contains(captured, outside)) << outside;
    EXPECT_EQ(world.scorer.ScorePointIgnoringOcclusion(pose, outside).score, 0.0) << outside;
  }

  // Turned around (yaw 180°), every point is behind the camera.
  CameraPose behind = pose;
  behind.R_world_cam = RotationZ(kPi);
  EXPECT_TRUE(Capture(world, behind).empty());
  for (std::uint32_t i = 0; i < 8; ++i) EXPECT_EQ(world.scorer.ScorePointIgnoringOcclusion(behind, i).score, 0.0);
}

// -----------------------------------------------------------------------------------------------
// Line of sight

TEST(ScoringLineOfSightTest, OccluderHidesAPointThatStillScoresWithoutOcclusion) {
  // Camera at the origin, wall at x = 10, a 2 m occluder at x = 7 around the axis. Point 0 (on the axis)
  // is behind it; point 1 at y = 3 is not (its ray is at y = 2.1 when it crosses x = 7).
  ScenarioSpec spec = WallSpec({{0, 0}, {3, 0}});
  AddQuadX(spec.mesh, 7.0, 0.0, 0.0, 1.0);
  const World world(std::move(spec));
  const CameraPose pose = LookingAlongX(Vec3(0, 0, 0));
  const auto captured = Capture(world, pose);
  EXPECT_FALSE(Contains(captured, 0));
  EXPECT_TRUE(Contains(captured, 1));
  EXPECT_NEAR(world.scorer.ScorePointIgnoringOcclusion(pose, 0).score, 2.0 / 2.71875, 1e-9);
}

TEST(ScoringLineOfSightTest, TheMarginIsTwoAndAHalfCentimetres) {
  // Point 0 lies on the wall itself (not self-occluded). Point 1 has a surface 2 cm in front of it
  // (x = 9.98, 2.04 cm along its ray: within the 2.5 cm margin, visible); point 2 has one 3 cm in front
  // (x = 9.97, 3.06 cm along the ray: hidden).
  ScenarioSpec spec = WallSpec({{0, 0}, {2, 0}, {-2, 0}});
  AddQuadX(spec.mesh, 9.98, 2.0, 0.0, 0.5);
  AddQuadX(spec.mesh, 9.97, -2.0, 0.0, 0.5);
  const World world(std::move(spec));
  const auto captured = Capture(world, LookingAlongX(Vec3(0, 0, 0)));
  EXPECT_TRUE(Contains(captured, 0));
  EXPECT_TRUE(Contains(captured, 1));
  EXPECT_FALSE(Contains(captured, 2));
}

// -----------------------------------------------------------------------------------------------
// Motion blur

TEST(ScoringBlurTest, LateralSpeedGivingTwoPixelsHalvesTheScore) {
  // Shift = f·(v·τ)/(d·c) px; 2 px at d = 5 needs v = 2·c·d/(f·τ) = 2·4.35e-6·5/(0.016·0.001) = 2.71875 m/s.
  const World world(WallSpec({{0, 0}}));
  for (const Vec3& direction : {Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(0, -1, 0)}) {
    CameraPose pose = LookingAlongX(Vec3(5, 0, 0));
    pose.linear_velocity_W_mps = 2.71875 * direction;
    const PointScore s = world.scorer.ScorePointIgnoringOcclusion(pose, 0);
    EXPECT_NEAR(s.q_blur, 0.5, 1e-9) << direction.transpose();
    EXPECT_DOUBLE_EQ(s.q_res, 1.0);
    EXPECT_NEAR(s.score, 0.5, 1e-9);
  }
  // Moving along the optical axis, the point on the axis does not move in the image.
  CameraPose forward = LookingAlongX(Vec3(5, 0, 0));
  forward.linear_velocity_W_mps = Vec3(3, 0, 0);
  EXPECT_DOUBLE_EQ(world.scorer.ScorePointIgnoringOcclusion(forward, 0).q_blur, 1.0);
}

TEST(ScoringBlurTest, GimbalYawRateAloneBlurs) {
  // Camera rotating at ω about z: the point on the axis at depth d moves at −ω·d along y, a shift of
  // f·ω·τ/c px whatever d; 2 px at ω = 2·c/(f·τ) = 0.54375 rad/s. The gimbal does not move the origin.
  // Body at (4.8, 0, 0.3) with yaw 0: the camera is at (5, 0, 0), 5 m from the wall.
  const World world(WallSpec({{0, 0}}));
  VehicleState vehicle;
  vehicle.position_m = Vec3(4.8, 0, 0.3);
  GimbalState gimbal;
  gimbal.yaw_rate_rps = 2.0 * kOnePixelRate;
  const CameraPose pose = ComputeCameraPose(vehicle, gimbal, CameraConfig{});
  EXPECT_TRUE(pose.position_W_m.isApprox(Vec3(5, 0, 0)));
  EXPECT_TRUE(pose.linear_velocity_W_mps.isZero());
  const PointScore s = world.scorer.ScorePointIgnoringOcclusion(pose, 0);
  EXPECT_NEAR(s.q_blur, 0.5, 1e-9);
  EXPECT_NEAR(s.score, 0.5, 1e-9);

  // Gimbal pitch rate alike (the point moves along z): 2 px.
  gimbal = GimbalState{};
  gimbal.pitch_rate_rps = 2.0 * kOnePixelRate;
  EXPECT_NEAR(world.scorer.ScorePointIgnoringOcclusion(ComputeCameraPose(vehicle, gimbal, CameraConfig{}), 0).q_blur,
              0.5, 1e-9);
}

TEST(ScoringBlurTest, BodyYawRateBlursWithTheLeverArm) {
  // Body yaw rate ω also swings the camera origin: v_cam = ω·z × (0.2, 0, −0.3) = (0, 0.2·ω, 0). The
  // point's image velocity is −ω·(d + 0.2) along y, a shift of f·ω·τ·(d + 0.2)/(d·c) px; at d = 5 that
  // is 2 px for ω = 0.54375/1.04 = 0.522837 rad/s.
  const World world(WallSpec({{0, 0}}));
  VehicleState vehicle;
  vehicle.position_m = Vec3(4.8, 0, 0.3);
  vehicle.angular_velocity_W_rps = Vec3(0, 0, 2.0 * kOnePixelRate / 1.04);
  const CameraPose pose = ComputeCameraPose(vehicle, GimbalState{}, CameraConfig{});
  EXPECT_NEAR(pose.linear_velocity_W_mps.y(), 0.2 * vehicle.angular_velocity_W_rps.z(), 1e-12);
  EXPECT_NEAR(world.scorer.ScorePointIgnoringOcclusion(pose, 0).q_blur, 0.5, 1e-9);
}

TEST(ScoringThresholdTest, CapturesBelowZeroPointTwoAreDropped) {
  // Depth 5 (q_res 1); lateral speed v gives a shift of v/1.359375 px (1.359375 = c·d/(f·τ) m/s per px),
  // so q_blur = 1.359375/v: v = 1.359375/0.21 = 6.4732 m/s scores 0.21 (kept), v = 1.359375/0.19 =
  // 7.1546 m/s scores 0.19 (dropped).
  const World world(WallSpec({{0, 0}}));
  const double per_px_mps = kOnePixelRate * 5.0;
  for (const auto& [score, kept] : {std::pair{0.21, true}, {0.19, false}}) {
    CameraPose pose = LookingAlongX(Vec3(5, 0, 0));
    pose.linear_velocity_W_mps = Vec3(0, per_px_mps / score, 0);
    EXPECT_NEAR(world.scorer.ScorePointIgnoringOcclusion(pose, 0).score, score, 1e-9);
    EXPECT_EQ(Contains(Capture(world, pose), 0), kept) << score;
  }
}

// -----------------------------------------------------------------------------------------------
// Spatial grid against brute force

struct GridComparison {
  std::size_t captured = 0;  // points the 200 captures scored
  std::size_t hidden = 0;    // points that passed every test but line of sight
};

// 2000 random points (random unit normals) and `occluders` random triangles of a few metres, all
// within ±half_extent_m of the origin; 200 random camera poses (some outside the points' bounds) with
// random velocities. Score() must agree exactly with a loop over every point.
GridComparison CompareGridWithBruteForce(const Vec3& half_extent_m, int occluders, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  const auto random_point = [&](double scale) {
    return Vec3(scale * half_extent_m.x() * unit(rng), scale * half_extent_m.y() * unit(rng),
                scale * half_extent_m.z() * unit(rng));
  };

  ScenarioSpec spec = BaseSpec(2.0);
  for (int t = 0; t < occluders; ++t) {
    const Vec3 a = random_point(1.0);
    spec.mesh.AddTriangle(a, a + 4.0 * Vec3(unit(rng), unit(rng), unit(rng)),
                          a + 4.0 * Vec3(unit(rng), unit(rng), unit(rng)));
  }
  for (std::uint32_t i = 0; i < 2000; ++i) {
    Vec3 normal;
    do normal = Vec3(unit(rng), unit(rng), unit(rng));
    while (normal.norm() < 0.1);
    spec.interest_points.push_back({i, random_point(1.0), normal.normalized()});
  }
  const World world(std::move(spec));
  const auto& points = world.scenario->interest_points();

  GridComparison result;
  std::vector<PointScore> grid;
  for (int k = 0; k < 200; ++k) {
    CameraPose pose;
    pose.position_W_m = random_point(1.2);
    pose.R_world_cam = RotationFromYawPitchRoll(angle(rng), angle(rng) / 2.0, angle(rng));
    pose.linear_velocity_W_mps = 2.0 * Vec3(unit(rng), unit(rng), unit(rng));
    pose.angular_velocity_W_rps = 0.3 * Vec3(unit(rng), unit(rng), unit(rng));

    std::vector<PointScore> brute;
    for (std::uint32_t i = 0; i < points.size(); ++i) {
      const PointScore s = world.scorer.ScorePointIgnoringOcclusion(pose, i);
      if (s.score < kMinCaptureScore) continue;
      if (world.caster.Occluded(Segment{pose.position_W_m, points[i].position_m}, kLineOfSightMargin_m)) {
        ++result.hidden;
      } else {
        brute.push_back(s);
      }
    }
    world.scorer.Score(pose, grid);
    EXPECT_EQ(grid.size(), brute.size()) << "pose " << k;
    for (std::size_t j = 0; j < std::min(grid.size(), brute.size()); ++j) {
      EXPECT_EQ(grid[j].index, brute[j].index);
      EXPECT_EQ(grid[j].score, brute[j].score);
      EXPECT_EQ(grid[j].q_blur, brute[j].q_blur);
      EXPECT_EQ(grid[j].q_res, brute[j].q_res);
    }
    result.captured += grid.size();
  }
  return result;
}

TEST(ScoringGridTest, SameResultsAsBruteForceInADenseCube) {
  // A 40 m cube: 3 cells of 15.5 m a side per axis; dense enough for many captures.
  const GridComparison c = CompareGridWithBruteForce(Vec3(20, 20, 20), 40, 20240611);
  EXPECT_GT(c.captured, 1000u);
  EXPECT_GT(c.hidden, 50u);
}

TEST(ScoringGridTest, SameResultsAsBruteForceInAWideSlab) {
  // 160 m x 160 m x 10 m: 11 x 11 x 1 cells, so a capture visits only a few of them.
  const GridComparison c = CompareGridWithBruteForce(Vec3(80, 80, 5), 200, 7);
  EXPECT_GT(c.captured, 300u);
  EXPECT_GT(c.hidden, 10u);
}

// -----------------------------------------------------------------------------------------------
// Score board

PointScore Scored(std::uint32_t index, double score) { return PointScore{index, 1.0, score, score}; }

TEST(ScoreBoardTest, KeepsTheBestCapturePerVehicle) {
  ScoreBoard board(2, 3);
  board.RecordCapture(0, {Scored(0, 0.5), Scored(2, 0.3)});
  board.RecordCapture(0, {Scored(0, 0.4), Scored(2, 0.9)});  // a lower later score does not lower point 0
  EXPECT_EQ(board.VehicleRecord(0), (std::vector<double>{0.5, 0.0, 0.9}));
  EXPECT_EQ(board.VehicleRecord(1), (std::vector<double>{0.0, 0.0, 0.0}));
}

TEST(ScoreBoardTest, TheGcsRecordsOnlyUploadsAndTakesTheMax) {
  ScoreBoard board(2, 3);
  board.RecordCapture(0, {Scored(0, 0.5), Scored(1, 0.25)});
  board.RecordCapture(1, {Scored(0, 0.75), Scored(2, 1.0)});
  EXPECT_EQ(board.GcsScore(), 0.0);
  EXPECT_EQ(board.GcsPointsDetected(), 0u);

  EXPECT_EQ(board.Upload(1), 2u);  // points 0 and 2
  EXPECT_EQ(board.GcsRecord(), (std::vector<double>{0.75, 0.0, 1.0}));
  EXPECT_EQ(board.Upload(0), 1u);  // only point 1: 0.5 < 0.75 on point 0
  EXPECT_EQ(board.GcsRecord(), (std::vector<double>{0.75, 0.25, 1.0}));
  EXPECT_EQ(board.Upload(0), 0u);
  EXPECT_DOUBLE_EQ(board.GcsScore(), 2.0);
  EXPECT_EQ(board.GcsPointsDetected(), 3u);
}

// -----------------------------------------------------------------------------------------------
// Camera pose

TEST(CameraPoseTest, MountOffsetFollowsTheFullBodyAttitude) {
  const CameraConfig camera;  // mount (0.2, 0, −0.3) m
  VehicleState vehicle;
  vehicle.position_m = Vec3(1, 2, 3);

  // Roll 30°: Rx·(0.2, 0, −0.3) = (0.2, 0.3·sin30°, −0.3·cos30°) = (0.2, 0.15, −0.259808).
  vehicle.roll_rad = DegToRad(30);
  CameraPose pose = ComputeCameraPose(vehicle, GimbalState{}, camera);
  EXPECT_TRUE(pose.position_W_m.isApprox(Vec3(1.2, 2.15, 3 - 0.3 * std::cos(DegToRad(30))), 1e-12));
  EXPECT_TRUE(pose.R_world_cam.isApprox(Mat3::Identity()));  // the stabilised camera ignores roll

  // Pitch 30°: Ry·(0.2, 0, −0.3) = (0.2·cos30° − 0.3·sin30°, 0, −0.2·sin30° − 0.3·cos30°)
  //                              = (0.023205, 0, −0.359808).
  vehicle.roll_rad = 0;
  vehicle.pitch_rad = DegToRad(30);
  pose = ComputeCameraPose(vehicle, GimbalState{}, camera);
  const double c30 = std::cos(DegToRad(30));
  EXPECT_TRUE(pose.position_W_m.isApprox(Vec3(1 + 0.2 * c30 - 0.15, 2, 3 - 0.1 - 0.3 * c30), 1e-12));
  EXPECT_TRUE(pose.R_world_cam.isApprox(Mat3::Identity()));

  // Yaw 90°: (0, 0.2, −0.3).
  vehicle.pitch_rad = 0;
  vehicle.yaw_rad = DegToRad(90);
  pose = ComputeCameraPose(vehicle, GimbalState{}, camera);
  EXPECT_TRUE(pose.position_W_m.isApprox(Vec3(1, 2.2, 2.7), 1e-12));
}

TEST(CameraPoseTest, PositiveGimbalPitchLooksDown) {
  // Ry(+30°)·x = (cos30°, 0, −sin30°): the optical axis points down.
  GimbalState gimbal;
  gimbal.pitch_rad = DegToRad(30);
  const CameraPose pose = ComputeCameraPose(VehicleState{}, gimbal, CameraConfig{});
  const Vec3 axis = pose.R_world_cam.col(0);
  EXPECT_LT(axis.z(), 0.0);
  EXPECT_NEAR(axis.z(), -0.5, 1e-12);
  EXPECT_NEAR(axis.x(), std::cos(DegToRad(30)), 1e-12);
  EXPECT_TRUE(IsRotation(pose.R_world_cam));
}

TEST(CameraPoseTest, CameraYawIsBodyYawPlusGimbalYaw) {
  VehicleState vehicle;
  vehicle.yaw_rad = DegToRad(40);
  vehicle.roll_rad = DegToRad(10);
  vehicle.pitch_rad = DegToRad(-5);
  GimbalState gimbal;
  gimbal.yaw_rad = DegToRad(25);
  gimbal.pitch_rad = DegToRad(20);
  const CameraPose pose = ComputeCameraPose(vehicle, gimbal, CameraConfig{});
  EXPECT_NEAR(YawOf(pose.R_world_cam), DegToRad(65), 1e-12);
  const Mat3 expected = RotationZ(DegToRad(65)) * Eigen::AngleAxisd(DegToRad(20), Vec3::UnitY()).toRotationMatrix();
  EXPECT_TRUE(pose.R_world_cam.isApprox(expected, 1e-12));
}

TEST(CameraPoseTest, LinearVelocityIncludesTheLeverArm) {
  // Level body, v = (1, 0, 0), ω = (0.5, 0, 0): ω × (0.2, 0, −0.3) = (0, 0.15, 0).
  VehicleState vehicle;
  vehicle.velocity_mps = Vec3(1, 0, 0);
  vehicle.angular_velocity_W_rps = Vec3(0.5, 0, 0);
  const CameraPose pose = ComputeCameraPose(vehicle, GimbalState{}, CameraConfig{});
  EXPECT_TRUE(pose.linear_velocity_W_mps.isApprox(Vec3(1, 0.15, 0), 1e-12));
  // Roll rate does not turn the stabilised camera.
  EXPECT_TRUE(pose.angular_velocity_W_rps.isZero());
}

TEST(CameraPoseTest, AngularVelocityMatchesTheDerivativeOfTheCameraRotation) {
  // [ω]× = Ṙ·Rᵀ, Ṙ by central differences of R_WC(ψ + ψ̇t, α + α̇t, β + β̇t) (roll and pitch constant,
  // so the body's world angular velocity is ψ̇·z).
  VehicleState vehicle;
  vehicle.yaw_rad = 0.3;
  vehicle.roll_rad = 0.1;
  vehicle.pitch_rad = -0.2;
  vehicle.angular_velocity_W_rps = Vec3(0, 0, 0.2);
  GimbalState gimbal{.pitch_rad = 0.5, .yaw_rad = 0.4, .pitch_rate_rps = 1.1, .yaw_rate_rps = -0.7};
  const CameraPose pose = ComputeCameraPose(vehicle, gimbal, CameraConfig{});

  const auto rotation_at = [&](double t) {
    VehicleState v = vehicle;
    v.yaw_rad += vehicle.angular_velocity_W_rps.z() * t;
    GimbalState g = gimbal;
    g.yaw_rad += gimbal.yaw_rate_rps * t;
    g.pitch_rad += gimbal.pitch_rate_rps * t;
    return ComputeCameraPose(v, g, CameraConfig{}).R_world_cam;
  };
  const double dt = 1e-6;
  const Mat3 R_dot = (rotation_at(dt) - rotation_at(-dt)) / (2.0 * dt);
  const Mat3 omega_cross = R_dot * pose.R_world_cam.transpose();
  const Vec3 omega(omega_cross(2, 1), omega_cross(0, 2), omega_cross(1, 0));
  EXPECT_TRUE(omega.isApprox(pose.angular_velocity_W_rps, 1e-7))
      << omega.transpose() << " vs " << pose.angular_velocity_W_rps.transpose();
  // At yaw ψ + α, the pitch axis is Rz(ψ + α)·y.
  const Vec3 pitch_axis = RotationZ(0.7).col(1);
  EXPECT_TRUE(pose.angular_velocity_W_rps.isApprox(Vec3(0, 0, 0.2 - 0.7) + 1.1 * pitch_axis, 1e-12));
}

}  // namespace
}  // namespace si::sim
