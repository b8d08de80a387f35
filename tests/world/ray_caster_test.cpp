#include "world/ray_caster.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <thread>
#include <vector>

#include "world/triangle_geometry.h"

namespace si {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A ray passing this close to a triangle edge (or a range end this close to a surface) may be
// answered either way: Embree works in single precision (metres).
constexpr double kAmbiguity_m = 1e-4;
constexpr double kDistanceTolerance_m = 1e-3;
// Longest stretch of a ray that can meet the random scene (its points lie within a 30 m cube).
constexpr double kSceneReach_m = 100.0;

// ---------------------------------------------------------------------------------------------
// Brute-force oracle: every triangle, in double.

struct OracleHit {
  bool hit = false;
  double distance_m = kInf;
  std::uint32_t triangle = 0;
  double second_distance_m = kInf;  // the next-nearest hit of another triangle
};

OracleHit BruteForceFirstHit(const TriangleMesh& mesh, const Vec3& origin, const Vec3& unit_direction,
                             double max_distance_m) {
  OracleHit best;
  for (std::uint32_t t = 0; t < mesh.TriangleCount(); ++t) {
    const auto d =
        IntersectRayTriangle(origin, unit_direction, mesh.Vertex(t, 0), mesh.Vertex(t, 1), mesh.Vertex(t, 2));
    if (!d || *d > max_distance_m) continue;
    if (*d < best.distance_m) {
      best.second_distance_m = best.distance_m;
      best = {.hit = true, .distance_m = *d, .triangle = t, .second_distance_m = best.second_distance_m};
    } else {
      best.second_distance_m = std::min(best.second_distance_m, *d);
    }
  }
  return best;
}

double BruteForceClosestDistance(const TriangleMesh& mesh, const Vec3& p) {
  double best = kInf;
  for (std::uint32_t t = 0; t < mesh.TriangleCount(); ++t) {
    best =
        std::min(best, (ClosestPointOnTriangle(p, mesh.Vertex(t, 0), mesh.Vertex(t, 1), mesh.Vertex(t, 2)) - p).norm());
  }
  return best;
}

// Distance between segments [p1, q1] and [p2, q2] (Ericson, Real-Time Collision Detection, 5.1.9).
double SegmentSegmentDistance(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2) {
  const Vec3 d1 = q1 - p1;
  const Vec3 d2 = q2 - p2;
  const Vec3 r = p1 - p2;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const double f = d2.dot(r);
  double s = 0.0;
  double t = 0.0;
  if (a == 0.0 && e == 0.0) return r.norm();
  if (a == 0.0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e == 0.0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;
      s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p1 + s * d1) - (p2 + t * d2)).norm();
}

// True if the answer for the ray [origin, origin + reach * unit_direction] is numerically ambiguous:
// it passes within kAmbiguity_m of a triangle edge, or one of its ends lies that close to a surface.
bool Ambiguous(const TriangleMesh& mesh, const Vec3& origin, const Vec3& unit_direction, double reach_m) {
  const Vec3 end = origin + std::min(reach_m, kSceneReach_m) * unit_direction;
  for (std::uint32_t t = 0; t < mesh.TriangleCount(); ++t) {
    const Vec3 a = mesh.Vertex(t, 0);
    const Vec3 b = mesh.Vertex(t, 1);
    const Vec3 c = mesh.Vertex(t, 2);
    for (const auto& [p, q] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
      if (SegmentSegmentDistance(origin, end, p, q) < kAmbiguity_m) return true;
    }
    if ((ClosestPointOnTriangle(origin, a, b, c) - origin).norm() < kAmbiguity_m) return true;
    if (std::isfinite(reach_m) && (ClosestPointOnTriangle(end, a, b, c) - end).norm() < kAmbiguity_m) return true;
  }
  return false;
}

// ---------------------------------------------------------------------------------------------
// Random scenes. Coordinates are rounded to float first, so that caster and oracle see the same input.

Vec3 RoundToFloat(const Vec3& v) { return v.cast<float>().cast<double>(); }

struct RandomScene {
  TriangleMesh mesh;
  std::vector<Ray> rays;
  std::vector<Segment> segments;
  std::vector<double> end_margins_m;
  std::vector<Vec3> points;
};

RandomScene MakeRandomScene(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> in_cube(0.0, 20.0);
  std::uniform_real_distribution<double> around(-3.0, 3.0);
  std::uniform_real_distribution<double> near_cube(-2.0, 22.0);
  std::normal_distribution<double> gaussian;
  const auto random_point = [&](auto& distribution) {
    return RoundToFloat(Vec3(distribution(rng), distribution(rng), distribution(rng)));
  };
  const auto random_direction = [&] { return Vec3(gaussian(rng), gaussian(rng), gaussian(rng)).normalized(); };

  RandomScene scene;
  for (int i = 0; i < 200; ++i) {
    const Vec3 center = random_point(in_cube);
    scene.mesh.AddTriangle(center + random_point(around), center + random_point(around), center + random_point(around));
  }
  std::uniform_real_distribution<double> max_distance(0.0, 30.0);
  std::uniform_real_distribution<double> direction_scale(0.1, 10.0);
  for (int i = 0; i < 2000; ++i) {
    // Every other ray is unbounded; directions of any length.
    scene.rays.push_back({.origin_m = random_point(near_cube),
                          .direction = direction_scale(rng) * random_direction(),
                          .max_distance_m = i % 2 == 0 ? kInf : max_distance(rng)});
  }
  std::uniform_real_distribution<double> margin(0.0, 2.0);
  for (int i = 0; i < 2000; ++i) {
    scene.segments.push_back({.from_m = random_point(near_cube), .to_m = random_point(near_cube)});
    scene.end_margins_m.push_back(i % 2 == 0 ? 0.0 : margin(rng));
  }
  std::uniform_real_distribution<double> around_cube(-5.0, 25.0);
  for (int i = 0; i < 500; ++i) scene.points.push_back(random_point(around_cube));
  return scene;
}

const RandomScene& SharedScene() {
  static const RandomScene scene = MakeRandomScene(20240611);
  return scene;
}

const RayCaster& SharedCaster() {
  static const RayCaster caster(SharedScene().mesh);
  return caster;
}

bool SameHit(const RayHit& a, const RayHit& b) {
  return a.hit == b.hit && a.distance_m == b.distance_m && a.triangle == b.triangle && a.normal_W == b.normal_W;
}

std::vector<RayHit> SingleHits(const RayCaster& caster, const std::vector<Ray>& rays) {
  std::vector<RayHit> hits;
  for (const Ray& ray : rays) hits.push_back(caster.FirstHit(ray));
  return hits;
}

// ---------------------------------------------------------------------------------------------
// Hand-worked cases.

// The unit square [0,1]^2 at z = 0, split along the diagonal x + y = 1.
TriangleMesh UnitSquare() {
  TriangleMesh mesh;
  mesh.AddTriangle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0));
  mesh.AddTriangle(Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0));
  return mesh;
}

TEST(TriangleGeometryTest, RayTriangleByHand) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_NEAR(*IntersectRayTriangle(Vec3(0.25, 0.25, 5), Vec3(0, 0, -1), a, b, c), 5.0, 1e-12);
  // t is in units of the direction's length; the test is two-sided.
  EXPECT_NEAR(*IntersectRayTriangle(Vec3(0.25, 0.25, 5), Vec3(0, 0, -2), a, b, c), 2.5, 1e-12);
  EXPECT_NEAR(*IntersectRayTriangle(Vec3(0.25, 0.25, -1), Vec3(0, 0, 1), a, b, c), 1.0, 1e-12);
  EXPECT_FALSE(IntersectRayTriangle(Vec3(0.25, 0.25, 5), Vec3(0, 0, 1), a, b, c));   // behind
  EXPECT_FALSE(IntersectRayTriangle(Vec3(0.75, 0.75, 5), Vec3(0, 0, -1), a, b, c));  // beside
  EXPECT_FALSE(IntersectRayTriangle(Vec3(0.25, 0.25, 0), Vec3(1, 0, 0), a, b, c));   // in-plane
  EXPECT_FALSE(IntersectRayTriangle(Vec3(0.25, 0.25, 5), Vec3::Zero(), a, b, c));
}

TEST(TriangleGeometryTest, ClosestPointByRegion) {
  const Vec3 a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  EXPECT_TRUE(ClosestPointOnTriangle(Vec3(0.5, 0.5, 3), a, b, c).isApprox(Vec3(0.5, 0.5, 0)));  // face
  EXPECT_TRUE(ClosestPointOnTriangle(Vec3(-1, -1, 1), a, b, c).isApprox(a));                    // vertex a
  EXPECT_TRUE(ClosestPointOnTriangle(Vec3(3, -1, 0), a, b, c).isApprox(b));                     // vertex b
  EXPECT_TRUE(ClosestPointOnTriangle(Vec3(-1, 5, 0), a, b, c).isApprox(c));                     // vertex c
  EXPECT_TRUE(ClosestPointOnTriangle(Vec3(1, -3, 2), a, b, c).isApprox(Vec3(1, 0, 0)));         // edge ab
  EXPECT_TRUE(ClosestPointOnTriangle(Vec3(-2, 1, 0), a, b, c).isApprox(Vec3(0, 1, 0)));         // edge ac
  EXPECT_TRUE(ClosestPointOnTriangle(Vec3(2, 2, 0), a, b, c).isApprox(Vec3(1, 1, 0)));          // edge bc
  // A degenerate (collinear) triangle behaves as its longest edge.
  EXPECT_TRUE(ClosestPointOnTriangle(Vec3(1, 1, 0), a, b, Vec3(1, 0, 0)).isApprox(Vec3(1, 0, 0)));
}

TEST(RayCasterTest, UnitSquareByHand) {
  const RayCaster caster(UnitSquare());
  EXPECT_EQ(caster.mesh(), UnitSquare());

  const RayHit down = caster.FirstHit({.origin_m = Vec3(0.25, 0.25, 5), .direction = Vec3(0, 0, -3)});
  ASSERT_TRUE(down.hit);
  EXPECT_NEAR(down.distance_m, 5.0, 1e-6);  // metres, whatever the direction's length
  EXPECT_EQ(down.triangle, 0u);
  EXPECT_TRUE(down.normal_W.isApprox(Vec3(0, 0, 1), 1e-12));

  const RayHit up = caster.FirstHit({.origin_m = Vec3(0.75, 0.75, -2), .direction = Vec3(0, 0, 1)});
  ASSERT_TRUE(up.hit);
  EXPECT_NEAR(up.distance_m, 2.0, 1e-6);
  EXPECT_EQ(up.triangle, 1u);
  EXPECT_TRUE(up.normal_W.isApprox(Vec3(0, 0, -1), 1e-12));  // faces the ray's origin

  // A slanted ray: from (0.25, 0.25, 1) towards (0.5, 0.5, 0) is sqrt(0.25^2 * 2 + 1) long.
  const RayHit slanted = caster.FirstHit({.origin_m = Vec3(0.25, 0.25, 1), .direction = Vec3(0.25, 0.25, -1)});
  ASSERT_TRUE(slanted.hit);
  EXPECT_NEAR(slanted.distance_m, std::sqrt(1.125), 1e-6);

  EXPECT_FALSE(caster.FirstHit({.origin_m = Vec3(0.25, 0.25, 5), .direction = Vec3(0, 0, 1)}).hit);
  EXPECT_FALSE(caster.FirstHit({.origin_m = Vec3(1.5, 0.25, 5), .direction = Vec3(0, 0, -1)}).hit);
  EXPECT_FALSE(caster.FirstHit({.origin_m = Vec3(0.25, 0.25, 5), .direction = Vec3::Zero()}).hit);
  // max_distance_m: 5 m away is out of reach of a 4.9 m ray.
  EXPECT_FALSE(
      caster.FirstHit({.origin_m = Vec3(0.25, 0.25, 5), .direction = Vec3(0, 0, -1), .max_distance_m = 4.9}).hit);
  EXPECT_TRUE(
      caster.FirstHit({.origin_m = Vec3(0.25, 0.25, 5), .direction = Vec3(0, 0, -1), .max_distance_m = 5.1}).hit);
}

TEST(RayCasterTest, OcclusionByHand) {
  const RayCaster caster(UnitSquare());
  const Segment through{.from_m = Vec3(0.25, 0.25, 5), .to_m = Vec3(0.25, 0.25, -1)};
  EXPECT_TRUE(caster.Occluded(through));
  EXPECT_TRUE(caster.Occluded(through, 0.9));   // ends at z = -0.1, past the square
  EXPECT_FALSE(caster.Occluded(through, 1.1));  // ends at z = 0.1, short of it
  EXPECT_FALSE(caster.Occluded(through, 6.5));  // a margin longer than the segment leaves nothing
  // A line of sight to a point on the surface, with the scoring's 2.5 cm margin.
  EXPECT_FALSE(caster.Occluded({.from_m = Vec3(0.25, 0.25, 5), .to_m = Vec3(0.25, 0.25, 0)}, 0.025));
  EXPECT_FALSE(caster.Occluded({.from_m = Vec3(2, 2, 1), .to_m = Vec3(3, 3, -1)}));
  EXPECT_FALSE(caster.Occluded({.from_m = Vec3(0.25, 0.25, 1), .to_m = Vec3(0.25, 0.25, 1)}));
}

TEST(RayCasterTest, ClosestDistanceByHand) {
  const RayCaster caster(UnitSquare());
  EXPECT_NEAR(*caster.ClosestDistance(Vec3(2, 0.5, 0), 10), 1.0, 1e-12);
  EXPECT_NEAR(*caster.ClosestDistance(Vec3(0.5, 0.5, 3), kInf), 3.0, 1e-12);
  EXPECT_NEAR(*caster.ClosestDistance(Vec3(2, 2, 0), 10), std::sqrt(2.0), 1e-12);
  EXPECT_FALSE(caster.ClosestDistance(Vec3(0.5, 0.5, 3), 2.0));
  EXPECT_FALSE(caster.ClosestDistance(Vec3(0.5, 0.5, 3), -1.0));
}

TEST(RayCasterTest, EmptyMeshMissesEverything) {
  const RayCaster caster{TriangleMesh{}};
  EXPECT_FALSE(caster.FirstHit({.origin_m = Vec3::Zero(), .direction = Vec3(1, 2, 3)}).hit);
  EXPECT_FALSE(caster.Occluded({.from_m = Vec3(-10, 0, 0), .to_m = Vec3(10, 0, 0)}));
  EXPECT_FALSE(caster.Overlaps({.center_m = Vec3::Zero(), .radius_m = 1.0, .half_height_m = 1.0}));
  EXPECT_FALSE(caster.ClosestDistance(Vec3::Zero(), kInf));

  const std::vector<Ray> rays(600, Ray{.origin_m = Vec3::Zero(), .direction = Vec3(0, 0, 1)});
  std::vector<RayHit> hits(rays.size(), RayHit{.hit = true});
  caster.FirstHits(rays, hits);
  EXPECT_TRUE(std::none_of(hits.begin(), hits.end(), [](const RayHit& h) { return h.hit; }));
  std::fill(hits.begin(), hits.end(), RayHit{.hit = true});
  caster.FirstHitsParallel(rays, hits);
  EXPECT_TRUE(std::none_of(hits.begin(), hits.end(), [](const RayHit& h) { return h.hit; }));
}

TEST(RayCasterTest, InvalidMeshIsAProgrammerError) {
  TriangleMesh mesh = UnitSquare();
  mesh.triangles.push_back({0, 1, 7});
  EXPECT_THROW(RayCaster{mesh}, std::logic_error);
}

TEST(RayCasterTest, MovedCasterKeepsWorking) {
  RayCaster first(UnitSquare());
  RayCaster second(std::move(first));
  EXPECT_TRUE(second.FirstHit({.origin_m = Vec3(0.25, 0.25, 5), .direction = Vec3(0, 0, -1)}).hit);
  RayCaster third{TriangleMesh{}};
  third = std::move(second);
  EXPECT_TRUE(third.FirstHit({.origin_m = Vec3(0.25, 0.25, 5), .direction = Vec3(0, 0, -1)}).hit);
}

// ---------------------------------------------------------------------------------------------
// Random scenes against the oracle.

TEST(RayCasterTest, FirstHitMatchesBruteForce) {
  const RandomScene& scene = SharedScene();
  const RayCaster& caster = SharedCaster();
  int hits = 0;
  int exempt = 0;
  for (const Ray& ray : scene.rays) {
    const Vec3 dir = ray.direction.normalized();
    const RayHit got = caster.FirstHit(ray);
    const OracleHit want = BruteForceFirstHit(scene.mesh, ray.origin_m, dir, ray.max_distance_m);
    if (got.hit) {
      ++hits;
      EXPECT_LE(got.distance_m, ray.max_distance_m);
      EXPECT_NEAR(got.normal_W.norm(), 1.0, 1e-12);
      EXPECT_LE(got.normal_W.dot(dir), 0.0);
    }
    const bool agree =
        got.hit == want.hit && (!got.hit || (std::abs(got.distance_m - want.distance_m) <= kDistanceTolerance_m &&
                                             (got.triangle == want.triangle ||
                                              want.second_distance_m - want.distance_m <= kDistanceTolerance_m)));
    if (agree) continue;
    ++exempt;
    EXPECT_TRUE(Ambiguous(scene.mesh, ray.origin_m, dir, ray.max_distance_m))
        << "origin " << ray.origin_m.transpose() << " dir " << dir.transpose() << " max " << ray.max_distance_m
        << ": caster " << got.hit << " " << got.distance_m << " #" << got.triangle << ", oracle " << want.hit << " "
        << want.distance_m << " #" << want.triangle;
  }
  // The scene is dense enough to test something, and exemptions stay rare.
  EXPECT_GT(hits, 400);
  EXPECT_LT(exempt, 20);
}

TEST(RayCasterTest, OcclusionMatchesBruteForce) {
  const RandomScene& scene = SharedScene();
  const RayCaster& caster = SharedCaster();
  int occluded = 0;
  int exempt = 0;
  for (std::size_t i = 0; i < scene.segments.size(); ++i) {
    const Segment& s = scene.segments[i];
    const double margin = scene.end_margins_m[i];
    const double length = (s.to_m - s.from_m).norm();
    const Vec3 dir = (s.to_m - s.from_m) / length;
    const bool got = caster.Occluded(s, margin);
    const bool want = length - margin > 0.0 && BruteForceFirstHit(scene.mesh, s.from_m, dir, length - margin).hit;
    occluded += got ? 1 : 0;
    if (got == want) continue;
    ++exempt;
    EXPECT_TRUE(Ambiguous(scene.mesh, s.from_m, dir, length - margin))
        << "segment " << s.from_m.transpose() << " -> " << s.to_m.transpose() << " margin " << margin;
  }
  EXPECT_GT(occluded, 400);
  EXPECT_LT(occluded, 1800);
  EXPECT_LT(exempt, 20);
}

TEST(RayCasterTest, EndMarginShortensTheSegment) {
  const RandomScene& scene = SharedScene();
  const RayCaster& caster = SharedCaster();
  // Segments ending exactly on the first hit: occluded without margin only at the hit itself; a 2.5 cm
  // margin always clears them.
  int tested = 0;
  for (const Ray& ray : scene.rays) {
    const RayHit hit = caster.FirstHit(ray);
    if (!hit.hit || hit.distance_m < 0.1) continue;
    const Vec3 dir = ray.direction.normalized();
    const Segment to_hit{.from_m = ray.origin_m, .to_m = ray.origin_m + hit.distance_m * dir};
    EXPECT_FALSE(caster.Occluded(to_hit, 0.025));
    EXPECT_TRUE(caster.Occluded({.from_m = ray.origin_m, .to_m = ray.origin_m + (hit.distance_m + 0.025) * dir}));
    ++tested;
  }
  EXPECT_GT(tested, 400);
}

// Bitwise equal: the random triangles share no edges, so no ray has two nearest triangles.
TEST(RayCasterTest, BatchedAndParallelMatchSingleCalls) {
  const RandomScene& scene = SharedScene();
  const RayCaster& caster = SharedCaster();
  const std::vector<RayHit> single = SingleHits(caster, scene.rays);

  std::vector<RayHit> batched(scene.rays.size());
  caster.FirstHits(scene.rays, batched);
  std::vector<RayHit> parallel(scene.rays.size());
  caster.FirstHitsParallel(scene.rays, parallel);
  for (std::size_t i = 0; i < scene.rays.size(); ++i) {
    EXPECT_TRUE(SameHit(batched[i], single[i])) << "ray " << i;
    EXPECT_TRUE(SameHit(parallel[i], single[i])) << "ray " << i;
  }

  for (const double margin : {0.0, 0.5}) {
    std::vector<std::uint8_t> occluded(scene.segments.size(), 7);
    caster.Occluded(scene.segments, occluded, margin);
    for (std::size_t i = 0; i < scene.segments.size(); ++i) {
      EXPECT_EQ(occluded[i], caster.Occluded(scene.segments[i], margin) ? 1 : 0) << "segment " << i;
    }
  }
  EXPECT_THROW(caster.FirstHits(scene.rays, std::span(batched).first(3)), std::logic_error);

  // Distances only, in 16-wide packets: the same hits and misses at the same distances. 1003 rays, so
  // the last packet is partly empty.
  std::vector<double> distances(scene.rays.size(), -1.0);
  caster.HitDistances(scene.rays, distances);
  for (std::size_t i = 0; i < scene.rays.size(); ++i) {
    if (single[i].hit) {
      EXPECT_EQ(distances[i], single[i].distance_m) << "ray " << i;
    } else {
      EXPECT_EQ(distances[i], std::numeric_limits<double>::infinity()) << "ray " << i;
    }
  }
  EXPECT_THROW(caster.HitDistances(scene.rays, std::span(distances).first(3)), std::logic_error);
}

// Rays through shared edges and vertices of a grid hit several triangles at the same distance. Any of
// them is a right answer (and batched and single calls may pick different ones); the distance is the
// same and the parallel batch still equals the serial one.
TEST(RayCasterTest, TiesOnSharedEdgesGiveATriangleThatIsHit) {
  TriangleMesh grid;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      const Vec3 a(i, j, 0), b(i + 1, j, 0), c(i + 1, j + 1, 0), d(i, j + 1, 0);
      grid.AddTriangle(a, b, c);
      grid.AddTriangle(a, c, d);
    }
  }
  const RayCaster caster(grid);
  const Vec3 origin(5.3, 4.7, 6.0);
  std::vector<Ray> rays;
  std::vector<Vec3> targets;
  for (int i = 1; i < 10; ++i) {
    for (int j = 1; j < 10; ++j) {
      for (const Vec3& offset : {Vec3(0, 0, 0), Vec3(0.5, 0, 0), Vec3(0, 0.5, 0), Vec3(0.5, 0.5, 0)}) {
        targets.push_back(Vec3(i, j, 0) + offset);
        rays.push_back({.origin_m = origin, .direction = targets.back() - origin});
      }
    }
  }
  std::vector<RayHit> batched(rays.size());
  caster.FirstHits(rays, batched);
  std::vector<RayHit> parallel(rays.size());
  caster.FirstHitsParallel(rays, parallel);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const RayHit single = caster.FirstHit(rays[i]);
    const double want = (targets[i] - origin).norm();
    for (const RayHit& got : {single, batched[i]}) {
      ASSERT_TRUE(got.hit) << "target " << targets[i].transpose();
      EXPECT_NEAR(got.distance_m, want, 1e-5);
      const Vec3 p = origin + got.distance_m * rays[i].direction.normalized();
      const Vec3 on_triangle = ClosestPointOnTriangle(p, grid.Vertex(got.triangle, 0), grid.Vertex(got.triangle, 1),
                                                      grid.Vertex(got.triangle, 2));
      EXPECT_LT((on_triangle - p).norm(), 1e-5) << "target " << targets[i].transpose();
      EXPECT_TRUE(got.normal_W.isApprox(Vec3(0, 0, 1), 1e-12));
    }
    EXPECT_TRUE(SameHit(parallel[i], batched[i]));
  }
}

TEST(RayCasterTest, ConcurrentQueriesAgree) {
  const RandomScene& scene = SharedScene();
  const RayCaster& caster = SharedCaster();
  const std::vector<RayHit> reference = SingleHits(caster, scene.rays);
  std::vector<std::optional<double>> closest_reference;
  for (const Vec3& p : scene.points) closest_reference.push_back(caster.ClosestDistance(p, 5.0));

  constexpr int kThreads = 4;
  std::vector<std::vector<RayHit>> hits(kThreads);
  std::vector<std::vector<std::optional<double>>> closest(kThreads);
  std::vector<std::thread> threads;
  for (int k = 0; k < kThreads; ++k) {
    threads.emplace_back([&, k] {
      const auto slot = static_cast<std::size_t>(k);
      hits[slot] = SingleHits(caster, scene.rays);
      for (const Vec3& p : scene.points) closest[slot].push_back(caster.ClosestDistance(p, 5.0));
    });
  }
  for (auto& thread : threads) thread.join();
  for (int k = 0; k < kThreads; ++k) {
    const auto slot = static_cast<std::size_t>(k);
    for (std::size_t i = 0; i < reference.size(); ++i) EXPECT_TRUE(SameHit(hits[slot][i], reference[i]));
    EXPECT_EQ(closest[slot], closest_reference);
  }
}

TEST(RayCasterTest, ClosestDistanceMatchesBruteForce) {
  const RandomScene& scene = SharedScene();
  const RayCaster& caster = SharedCaster();
  int found = 0;
  for (std::size_t i = 0; i < scene.points.size(); ++i) {
    const Vec3& p = scene.points[i];
    const double max_distance = i % 3 == 0 ? kInf : 0.01 * static_cast<double>(i % 300);
    const double want = BruteForceClosestDistance(scene.mesh, p);
    const std::optional<double> got = caster.ClosestDistance(p, max_distance);
    if (want <= max_distance) {
      ASSERT_TRUE(got) << "point " << p.transpose() << " max " << max_distance;
      EXPECT_NEAR(*got, want, 1e-12);
      ++found;
    } else {
      EXPECT_FALSE(got) << "point " << p.transpose() << " max " << max_distance;
    }
  }
  EXPECT_GT(found, 200);
}

}  // namespace
}  // namespace si
