// The explorers' rotating VLP-16 (docs/caric-rules.md §5), checked against closed boxes whose
// ranges are known in closed form.

#include "sim/lidar.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

namespace si::sim {
namespace {

// Embree works in single precision: a few 1e-6 relative on ranges of tens of metres.
constexpr double kOnFace_m = 1e-3;

// The closed, axis-aligned cube of half side `half_m` around `center_m`: 6 faces, 12 triangles.
TriangleMesh Cube(const Vec3& center_m, double half_m) {
  TriangleMesh mesh;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    for (const double side : {-1.0, 1.0}) {
      Vec3 corner[4];
      for (int k = 0; k < 4; ++k) {
        corner[k] = center_m;
        corner[k][axis] += side * half_m;
        corner[k][u] += (k == 1 || k == 2 ? 1.0 : -1.0) * half_m;
        corner[k][v] += (k >= 2 ? 1.0 : -1.0) * half_m;
      }
      mesh.AddTriangle(corner[0], corner[1], corner[2]);
      mesh.AddTriangle(corner[0], corner[2], corner[3]);
    }
  }
  return mesh;
}

// Distance from `origin` (inside the cube) along the unit `direction` to the cube's surface: the
// nearest of the three face planes the direction points at.
double RangeInCube(const Vec3& center_m, double half_m, const Vec3& origin_m, const Vec3& direction) {
  double range = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (direction[i] == 0.0) continue;
    const double face = center_m[i] + std::copysign(half_m, direction[i]);
    range = std::min(range, (face - origin_m[i]) / direction[i]);
  }
  return range;
}

// The beam directions re-derived from the spec, in the same (azimuth-major) order as the lidar:
// elevation −15° + 2°·b (b = 0..15), azimuth 360°·a/440, d = (cos el cos az, cos el sin az, sin el).
Vec3 SpecBeam(int azimuth_index, int beam_index) {
  const double el = DegToRad(-15.0 + 2.0 * beam_index);
  const double az = DegToRad(360.0 * azimuth_index / 440.0);
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

Mat3 RotationX(double angle_rad) { return Eigen::AngleAxisd(angle_rad, Vec3::UnitX()).toRotationMatrix(); }

// Triangle wave at 45°/s between ±90°, starting at 0 and rising: 8 s period.
TEST(LidarServo, TiltIsATriangleWave) {
  const Lidar lidar;
  const struct {
    double t_s, tilt_deg;
  } expected[] = {{0, 0},   {1, 45},  {2, 90}, {3, 45},  {4, 0},     {5, -45},
                  {6, -90}, {7, -45}, {8, 0},  {10, 90}, {0.5, 22.5}};
  for (const auto& e : expected) EXPECT_NEAR(RadToDeg(lidar.TiltAt(e.t_s)), e.tilt_deg, 1e-9) << "t = " << e.t_s;
}

TEST(LidarRays, PatternFollowsTheSpec) {
  const Lidar lidar;
  EXPECT_EQ(lidar.RaysPerScan(), 16 * 440);
  std::vector<Ray> rays;
  const Vec3 p(1, 2, 3);
  lidar.BuildRays(Mat3::Identity(), p, 0.0, rays);  // tilt 0, level body
  ASSERT_EQ(rays.size(), 7040u);
  std::set<long> elevations_mdeg;
  for (int a = 0; a < 440; ++a) {
    for (int b = 0; b < 16; ++b) {
      const Ray& ray = rays[static_cast<std::size_t>(a * 16 + b)];
      EXPECT_LT((ray.direction - SpecBeam(a, b)).norm(), 1e-12);
      EXPECT_NEAR(ray.direction.norm(), 1.0, 1e-12);
      EXPECT_EQ(ray.origin_m, Vec3(1, 2, 3.2));
      EXPECT_EQ(ray.max_distance_m, 50.0);
      elevations_mdeg.insert(std::lround(RadToDeg(std::asin(ray.direction.z())) * 1000.0));
    }
  }
  // 16 elevations: −15°, −13°, ..., +15° (no horizontal beam).
  EXPECT_EQ(elevations_mdeg.size(), 16u);
  EXPECT_EQ(*elevations_mdeg.begin(), -15000);
  EXPECT_EQ(*elevations_mdeg.rbegin(), 15000);
  // Azimuth step 360/440 = 0.8182°: the beam at index 16 (azimuth 1, elevation −15°).
  EXPECT_NEAR(std::atan2(rays[16].direction.y(), rays[16].direction.x()), DegToRad(360.0 / 440.0), 1e-12);
}

// The rays cast in tiles are BuildRays' rays, bit for bit, permuted by CastOrder (a permutation).
TEST(LidarRays, CastRaysAreTheBeamRaysInCastOrder) {
  const Lidar lidar;
  std::vector<Ray> rays;
  std::vector<Ray> cast;
  const Mat3 R = Eigen::AngleAxisd(0.3, Vec3(0.2, 0.5, 1.0).normalized()).toRotationMatrix();
  lidar.BuildRays(R, Vec3(4, -2, 7), 1.3, rays);
  lidar.BuildCastRays(R, Vec3(4, -2, 7), 1.3, cast);
  const std::vector<std::uint32_t>& order = lidar.CastOrder();
  ASSERT_EQ(cast.size(), rays.size());
  ASSERT_EQ(order.size(), rays.size());
  std::vector<bool> used(rays.size(), false);
  for (std::size_t k = 0; k < cast.size(); ++k) {
    ASSERT_LT(order[k], rays.size());
    EXPECT_FALSE(used[order[k]]);
    used[order[k]] = true;
    EXPECT_EQ(cast[k].direction, rays[order[k]].direction);
    EXPECT_EQ(cast[k].origin_m, rays[order[k]].origin_m);
  }
  // The first tile: azimuths 0-3 x beams 0-3.
  EXPECT_EQ(order[0], 0u);
  EXPECT_EQ(order[1], 1u);
  EXPECT_EQ(order[4], 16u);
}

// At tilt +90° (t = 2 s), Rx(90°)·(x, y, z) = (x, −z, y): the sensor's z axis becomes the body's −y,
// the scan plane becomes vertical (the x–z plane), and the +15° beam at azimuth 0 points to
// (cos 15°, −sin 15°, 0).
TEST(LidarRays, ServoTiltsAboutBodyX) {
  const Lidar lidar;
  std::vector<Ray> rays;
  lidar.BuildRays(Mat3::Identity(), Vec3::Zero(), 2.0, rays);
  const Vec3 top_beam = rays[15].direction;
  EXPECT_LT((top_beam - Vec3(std::cos(DegToRad(15.0)), -std::sin(DegToRad(15.0)), 0.0)).norm(), 1e-12);
  // Azimuth 90° (index 110), elevation −15° (beam 0): S (0, cos 15°, −sin 15°) → (0, sin 15°, cos 15°).
  EXPECT_LT((rays[110 * 16].direction - Vec3(0.0, std::sin(DegToRad(15.0)), std::cos(DegToRad(15.0)))).norm(), 1e-12);
}

// The vehicle at the centre of a closed 20 m cube: every ray hits a face, so all 7,040 points come
// back, each on a face and at the closed-form range along its own ray. For example the +1° beam at
// azimuth 0 and tilt 0 leaves 0.2 m above the centre and meets the x face at range 10/cos 1° =
// 10.0015 m, at height 0.2 + 10·tan 1° = 0.3746 m above the centre.
TEST(LidarScan, ClosedCubeReturnsEveryPointOnItsFaces) {
  const Vec3 center(5, -3, 20);
  constexpr double kHalf = 10.0;
  const RayCaster caster(Cube(center, kHalf));
  const Lidar lidar;
  for (const double t : {0.0, 0.7, 2.0, 5.3, 6.0}) {
    LidarScan scan;
    lidar.Scan(caster, Mat3::Identity(), center, t, scan);
    EXPECT_EQ(scan.time_s, t);
    EXPECT_EQ(scan.origin_W_m, center + Vec3(0, 0, 0.2));
    ASSERT_EQ(scan.points_W_m.size(), 7040u) << "t = " << t;
    const Mat3 R_world_sensor = RotationX(lidar.TiltAt(t));
    double worst_face = 0.0;
    double worst_point = 0.0;
    for (int a = 0; a < 440; ++a) {
      for (int b = 0; b < 16; ++b) {
        const Vec3& point = scan.points_W_m[static_cast<std::size_t>(a * 16 + b)];
        worst_face = std::max(worst_face, std::abs((point - center).cwiseAbs().maxCoeff() - kHalf));
        const Vec3 d = R_world_sensor * SpecBeam(a, b);
        const Vec3 expected = scan.origin_W_m + RangeInCube(center, kHalf, scan.origin_W_m, d) * d;
        worst_point = std::max(worst_point, (point - expected).norm());
      }
    }
    EXPECT_LT(worst_face, kOnFace_m) << "t = " << t;
    EXPECT_LT(worst_point, kOnFace_m) << "t = " << t;
    if (t == 0.0) {
      const Vec3 up_one_degree = scan.points_W_m[8];  // azimuth 0, beam 8 (+1°)
      EXPECT_NEAR((up_one_degree - scan.origin_W_m).norm(), kHalf / std::cos(DegToRad(1.0)), kOnFace_m);
      EXPECT_NEAR(up_one_degree.z() - center.z(), 0.2 + kHalf * std::tan(DegToRad(1.0)), kOnFace_m);
    }
  }
}

// The sensor sits 0.2 m above the body centre along the body z axis. With the body rolled +90°
// (R = Rx(90°)), body z is world −y, so the origin is 0.2 m toward −y; in general it is p + R·(0, 0, 0.2)
// and the rays are R·Rx(tilt)·d_S.
TEST(LidarScan, SensorOriginFollowsTheBodyAttitude) {
  const Vec3 center(0, 0, 30);
  constexpr double kHalf = 12.0;
  const RayCaster caster(Cube(center, kHalf));
  const Lidar lidar;
  const Vec3 body(1.0, -2.0, 31.0);

  LidarScan rolled;
  lidar.Scan(caster, RotationFromYawPitchRoll(0.0, 0.0, kPi / 2), body, 0.0, rolled);
  EXPECT_LT((rolled.origin_W_m - (body + Vec3(0, -0.2, 0))).norm(), 1e-12);

  const Mat3 R = RotationFromYawPitchRoll(0.7, -0.3, 0.4);
  const double t = 1.3;
  LidarScan scan;
  lidar.Scan(caster, R, body, t, scan);
  EXPECT_LT((scan.origin_W_m - (body + R * Vec3(0, 0, 0.2))).norm(), 1e-12);
  ASSERT_EQ(scan.points_W_m.size(), 7040u);
  const Mat3 R_world_sensor = R * RotationX(lidar.TiltAt(t));
  double worst = 0.0;
  for (int a = 0; a < 440; ++a) {
    for (int b = 0; b < 16; ++b) {
      const Vec3 d = R_world_sensor * SpecBeam(a, b);
      const Vec3 expected = scan.origin_W_m + RangeInCube(center, kHalf, scan.origin_W_m, d) * d;
      worst = std::max(worst, (scan.points_W_m[static_cast<std::size_t>(a * 16 + b)] - expected).norm());
    }
  }
  EXPECT_LT(worst, kOnFace_m);
}

// A 120 m cube: every face is at least 60 m away, beyond the 50 m range. Nothing comes back.
TEST(LidarScan, NothingBeyondFiftyMetres) {
  const Vec3 center(0, 0, 0);
  const RayCaster caster(Cube(center, 60.0));
  LidarScan scan;
  Lidar().Scan(caster, Mat3::Identity(), center, 0.0, scan);
  EXPECT_TRUE(scan.points_W_m.empty());
}

// Returns closer than 0.9 m are dropped. In a cube of half side 0.8 m centred on the sensor, ranges
// run from 0.8 m (straight at a face) to 0.8·√3 = 1.39 m (at a corner): the count kept must equal the
// closed-form count of rays longer than 0.9 m, and all kept points are beyond 0.9 m. In a cube of half
// side 0.5 m (ranges at most 0.87 m) nothing is kept.
TEST(LidarScan, ReturnsCloserThanMinRangeAreDropped) {
  const Lidar lidar;
  const Vec3 body(0, 0, 5);
  const Vec3 origin = body + Vec3(0, 0, 0.2);
  {
    const RayCaster caster(Cube(origin, 0.8));
    LidarScan scan;
    lidar.Scan(caster, Mat3::Identity(), body, 0.0, scan);
    std::size_t expected = 0;
    std::size_t ambiguous = 0;
    for (int a = 0; a < 440; ++a) {
      for (int b = 0; b < 16; ++b) {
        const double r = RangeInCube(origin, 0.8, origin, SpecBeam(a, b));
        expected += r > 0.9 ? 1 : 0;
        ambiguous += std::abs(r - 0.9) < 1e-4 ? 1 : 0;
      }
    }
    ASSERT_EQ(ambiguous, 0u);
    EXPECT_GT(expected, 0u);
    EXPECT_LT(expected, 7040u);
    EXPECT_EQ(scan.points_W_m.size(), expected);
    for (const Vec3& p : scan.points_W_m) EXPECT_GT((p - origin).norm(), 0.9);
  }
  {
    const RayCaster caster(Cube(origin, 0.5));
    LidarScan scan;
    lidar.Scan(caster, Mat3::Identity(), body, 0.0, scan);
    EXPECT_TRUE(scan.points_W_m.empty());
  }
}

// The silent rays of a scan are the beams that returned nothing: with a 4 m cube 10 m off to one side,
// every beam is either a point or silent, none of the silent ones hits the cube within range, the
// azimuth stride keeps every stride-th azimuth's, and a scan that does not fit the pattern (no
// attitude, a point taken out) says so and gives none.
TEST(LidarScan, SilentRaysAreTheBeamsWithoutAReturn) {
  const RayCaster caster(Cube(Vec3(10.0, 0.0, 0.0), 2.0));
  const Lidar lidar;
  const Mat3 R = RotationFromYawPitchRoll(0.3, 0.1, -0.2);
  LidarScan scan;
  lidar.Scan(caster, R, Vec3::Zero(), 0.7, scan);
  ASSERT_GT(scan.points_W_m.size(), 100u);
  ASSERT_LT(scan.points_W_m.size(), 7040u);

  std::vector<Vec3> silent;
  ASSERT_TRUE(lidar.SilentRays(scan, 1, silent));
  EXPECT_EQ(silent.size() + scan.points_W_m.size(), 7040u);
  std::vector<Ray> rays;
  for (const Vec3& d : silent) rays.push_back({.origin_m = scan.origin_W_m, .direction = d, .max_distance_m = 50.0});
  std::vector<double> distances(rays.size());
  caster.HitDistances(rays, distances);
  for (const double d : distances) EXPECT_FALSE(d > 0.9 && d < 50.0) << d;

  std::vector<Vec3> strided;
  ASSERT_TRUE(lidar.SilentRays(scan, 4, strided));
  EXPECT_LT(strided.size(), silent.size() / 3);
  EXPECT_GT(strided.size(), silent.size() / 5);

  LidarScan no_attitude = scan;
  no_attitude.R_world_sensor.reset();
  EXPECT_FALSE(lidar.SilentRays(no_attitude, 1, silent));
  EXPECT_TRUE(silent.empty());
  LidarScan tampered = scan;
  tampered.points_W_m.push_back(scan.origin_W_m + Vec3(0.0, 0.0, 30.0) + Vec3(0.01, 0.02, 0.0));
  EXPECT_FALSE(lidar.SilentRays(tampered, 1, silent));
  EXPECT_TRUE(silent.empty());
}

}  // namespace
}  // namespace si::sim
