// The vehicle-body overlap query (docs/caric-rules.md §3, §10): RayCaster::Overlaps and the exact
// triangle test under it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "world/ray_caster.h"
#include "world/triangle_geometry.h"

namespace si {
namespace {

constexpr double kMm = 1e-3;

// An explorer's body (radius 0.63 m, half-height 0.16 m) hovering at (1, 2, 3).
const VerticalCylinder kBody{.center_m = Vec3(1, 2, 3), .radius_m = 0.63, .half_height_m = 0.16};

// A square of side 2 * half_size (two triangles) in the horizontal plane z, centred on (x, y).
TriangleMesh HorizontalQuad(double x, double y, double z, double half_size) {
  TriangleMesh mesh;
  const Vec3 a(x - half_size, y - half_size, z), b(x + half_size, y - half_size, z);
  const Vec3 c(x + half_size, y + half_size, z), d(x - half_size, y + half_size, z);
  mesh.AddTriangle(a, b, c);
  mesh.AddTriangle(a, c, d);
  return mesh;
}

// A wall in the vertical plane x = const, 10 m wide and 10 m tall around (y, z).
TriangleMesh WallAtX(double x, double y, double z) {
  TriangleMesh mesh;
  const Vec3 a(x, y - 5, z - 5), b(x, y + 5, z - 5), c(x, y + 5, z + 5), d(x, y - 5, z + 5);
  mesh.AddTriangle(a, b, c);
  mesh.AddTriangle(a, c, d);
  return mesh;
}

TriangleMesh OneTriangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  TriangleMesh mesh;
  mesh.AddTriangle(a, b, c);
  return mesh;
}

bool Overlaps(const TriangleMesh& mesh, const VerticalCylinder& body = kBody, const OverlapOptions& options = {}) {
  return RayCaster(mesh).Overlaps(body, options);
}

TEST(BodyOverlapTest, HorizontalPlaneAtTheSlabFaces) {
  const double top = kBody.center_m.z() + kBody.half_height_m;
  const double bottom = kBody.center_m.z() - kBody.half_height_m;
  EXPECT_TRUE(Overlaps(HorizontalQuad(1, 2, top - kMm, 10)));
  EXPECT_FALSE(Overlaps(HorizontalQuad(1, 2, top + kMm, 10)));
  EXPECT_TRUE(Overlaps(HorizontalQuad(1, 2, bottom + kMm, 10)));
  EXPECT_FALSE(Overlaps(HorizontalQuad(1, 2, bottom - kMm, 10)));
  EXPECT_TRUE(Overlaps(HorizontalQuad(1, 2, 3, 10)));
}

TEST(BodyOverlapTest, VerticalWallBesideTheAxis) {
  const double r = kBody.radius_m;
  EXPECT_TRUE(Overlaps(WallAtX(1 + r - kMm, 2, 3)));
  EXPECT_FALSE(Overlaps(WallAtX(1 + r + kMm, 2, 3)));
  EXPECT_TRUE(Overlaps(WallAtX(1 - r + kMm, 2, 3)));
  EXPECT_FALSE(Overlaps(WallAtX(1 - r - kMm, 2, 3)));
  // A wall through the axis whose bottom edge is just above the body.
  EXPECT_FALSE(Overlaps(WallAtX(1, 2, 3 + kBody.half_height_m + 5 + kMm)));
  EXPECT_TRUE(Overlaps(WallAtX(1, 2, 3 + kBody.half_height_m + 5 - kMm)));
}

TEST(BodyOverlapTest, VertexPokingIntoTheSide) {
  const double r = kBody.radius_m;
  const Vec3 far1(1 + 3, 2 - 1, 3 - 1), far2(1 + 3, 2 + 1, 3 + 1.5);
  EXPECT_TRUE(Overlaps(OneTriangle(Vec3(1 + r - 0.01, 2, 3.05), far1, far2)));
  EXPECT_FALSE(Overlaps(OneTriangle(Vec3(1 + r + 0.01, 2, 3.05), far1, far2)));
  // The same vertex, poking in but above the body.
  EXPECT_FALSE(Overlaps(OneTriangle(Vec3(1 + r - 0.01, 2, 3.3), Vec3(4, 1, 3.4), Vec3(4, 3, 4.5))));
}

TEST(BodyOverlapTest, SmallTriangleInside) {
  EXPECT_TRUE(Overlaps(OneTriangle(Vec3(1.0, 2.0, 3.0), Vec3(1.05, 2.0, 3.02), Vec3(1.0, 2.05, 2.97))));
  EXPECT_TRUE(Overlaps(OneTriangle(Vec3(1.5, 2.0, 3.1), Vec3(1.55, 2.0, 3.12), Vec3(1.5, 2.05, 3.07))));
}

TEST(BodyOverlapTest, TriangleSurroundingTheBody) {
  // Gently tilted, the whole triangle within the slab: only the inside test can see it.
  EXPECT_TRUE(Overlaps(OneTriangle(Vec3(-9, -8, 2.9), Vec3(11, -8, 2.9), Vec3(1, 12, 3.1))));
  // Steep: the slab cuts a strip |y - y0| <= 0.32 out of it (z - 3 = 0.5 (y - y0)).
  const auto steep = [](double y0) {
    return OneTriangle(Vec3(-9, y0 - 10, -2), Vec3(11, y0 - 10, -2), Vec3(1, y0 + 10, 8));
  };
  const double strip = 2 * kBody.half_height_m;
  EXPECT_TRUE(Overlaps(steep(2)));
  EXPECT_TRUE(Overlaps(steep(2 + kBody.radius_m + strip - kMm)));
  EXPECT_FALSE(Overlaps(steep(2 + kBody.radius_m + strip + kMm)));
  EXPECT_FALSE(Overlaps(steep(2 - kBody.radius_m - strip - kMm)));
}

TEST(BodyOverlapTest, GroundIsIgnoredUnlessAsked) {
  // A photographer resting on the ground: body centre at 0.1 m, slab [-0.06, 0.26].
  const VerticalCylinder resting{.center_m = Vec3(0, 0, 0.1), .radius_m = 0.32, .half_height_m = 0.16};
  const TriangleMesh ground = HorizontalQuad(0, 0, 0.02, 50);
  EXPECT_FALSE(Overlaps(ground, resting));
  EXPECT_TRUE(Overlaps(ground, resting, {.ground_tolerance_m = -1}));
  EXPECT_TRUE(Overlaps(ground, resting, {.ground_tolerance_m = 0.01}));
  // One vertex off the ground makes it structure.
  EXPECT_TRUE(Overlaps(OneTriangle(Vec3(-5, -5, 0.02), Vec3(5, -5, 0.02), Vec3(0, 5, 0.5)), resting));
}

// Cases where clipping leaves a point, a segment or a vertical polygon (exactly representable numbers).
TEST(BodyOverlapTest, DegenerateClippedPolygons) {
  const Vec3 c(1, 2, 3);
  const double r = 0.5, h = 0.25;
  // Only the lowest vertex reaches the top face, on the axis.
  EXPECT_TRUE(TriangleTouchesVerticalCylinder(Vec3(1, 2, 3.25), Vec3(2, 2, 4), Vec3(1, 3, 4), c, r, h));
  EXPECT_FALSE(TriangleTouchesVerticalCylinder(Vec3(1, 2, 3.25 + 1e-9), Vec3(2, 2, 4), Vec3(1, 3, 4), c, r, h));
  // An edge lying in the top face at distance 0.5 (the rim) or 0.5 + 1 mm from the axis.
  EXPECT_TRUE(TriangleTouchesVerticalCylinder(Vec3(0, 2.5, 3.25), Vec3(2, 2.5, 3.25), Vec3(1, 3, 4), c, r, h));
  EXPECT_FALSE(TriangleTouchesVerticalCylinder(Vec3(0, 2.501, 3.25), Vec3(2, 2.501, 3.25), Vec3(1, 3, 4), c, r, h));
  // A vertical triangle (its projection is a segment) crossing the slab beside the axis.
  EXPECT_TRUE(TriangleTouchesVerticalCylinder(Vec3(0, 2.4, 0), Vec3(2, 2.4, 0), Vec3(1, 2.4, 6), c, r, h));
  EXPECT_FALSE(TriangleTouchesVerticalCylinder(Vec3(0, 2.6, 0), Vec3(2, 2.6, 0), Vec3(1, 2.6, 6), c, r, h));
  // The projected segment's line passes through the axis but the segment itself stops short of it.
  EXPECT_FALSE(TriangleTouchesVerticalCylinder(Vec3(1.6, 2, 0), Vec3(3, 2, 0), Vec3(2, 2, 6), c, r, h));
  // A degenerate triangle (all three vertices on a line) through the body.
  EXPECT_TRUE(TriangleTouchesVerticalCylinder(Vec3(0, 2, 3), Vec3(1, 2, 3), Vec3(2, 2, 3), c, r, h));
  // A cylinder of zero size is a point.
  EXPECT_TRUE(TriangleTouchesVerticalCylinder(Vec3(0, 0, 3), Vec3(4, 0, 3), Vec3(0, 4, 3), c, 0.0, 0.0));
}

// ---------------------------------------------------------------------------------------------
// Randomized: the exact test against dense sampling, and the BVH query against a loop over triangles.

// Distance from p to the solid cylinder (0 inside).
double DistanceToCylinder(const Vec3& p, const Vec3& center, double radius, double half_height) {
  const double radial = std::max(0.0, std::hypot(p.x() - center.x(), p.y() - center.y()) - radius);
  const double vertical = std::max(0.0, std::abs(p.z() - center.z()) - half_height);
  return std::hypot(radial, vertical);
}

struct RandomTriangle {
  Vec3 a, b, c;
};

// Triangles around a unit-ish cylinder at the origin: generic, vertical, horizontal and slivers.
RandomTriangle MakeRandomTriangle(std::mt19937& rng, int kind) {
  std::uniform_real_distribution<double> xy(-1.5, 1.5);
  std::uniform_real_distribution<double> z(-0.8, 0.8);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto point = [&] { return Vec3(xy(rng), xy(rng), z(rng)); };
  switch (kind % 4) {
    case 0:
      return {point(), point(), point()};
    case 1: {  // vertical: the three projections on one line
      const Vec3 p = point(), q = point();
      const Vec3 on_line = p + unit(rng) * (q - p);
      return {p, q, Vec3(on_line.x(), on_line.y(), z(rng))};
    }
    case 2: {  // horizontal
      const double height = z(rng);
      Vec3 p = point(), q = point(), s = point();
      p.z() = q.z() = s.z() = height;
      return {p, q, s};
    }
    default: {  // a sliver: the third vertex close to the first edge
      const Vec3 p = point(), q = point();
      const Vec3 s = p + unit(rng) * (q - p) + 0.01 * (point() - p);
      return {p, q, s};
    }
  }
}

TEST(BodyOverlapTest, ExactTestAgreesWithDenseSampling) {
  constexpr int kSubdivisions = 64;
  std::mt19937 rng(7);
  const Vec3 center = Vec3::Zero();
  const double radius = 0.63, half_height = 0.16;
  int touching = 0;
  constexpr int kTriangles = 3000;
  for (int k = 0; k < kTriangles; ++k) {
    const auto [a, b, c] = MakeRandomTriangle(rng, k);
    const bool exact = TriangleTouchesVerticalCylinder(a, b, c, center, radius, half_height);
    double min_sampled = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= kSubdivisions; ++i) {
      for (int j = 0; i + j <= kSubdivisions; ++j) {
        const Vec3 p =
            a + (static_cast<double>(i) / kSubdivisions) * (b - a) + (static_cast<double>(j) / kSubdivisions) * (c - a);
        min_sampled = std::min(min_sampled, DistanceToCylinder(p, center, radius, half_height));
      }
    }
    // Every point of the triangle lies within (longest edge) / kSubdivisions of a sample, and the
    // distance to the cylinder is 1-Lipschitz: a touching triangle has a sample at most that far.
    const double spacing = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()}) / kSubdivisions;
    if (min_sampled == 0.0) {
      EXPECT_TRUE(exact) << "triangle " << k << " has a sample inside the body";
    }
    if (exact) {
      EXPECT_LE(min_sampled, spacing + 1e-12) << "triangle " << k << " is far from every sample";
    }
    touching += exact ? 1 : 0;
  }
  // Both answers occur often enough for the comparison to mean something.
  EXPECT_GT(touching, kTriangles / 10);
  EXPECT_LT(touching, kTriangles * 9 / 10);
}

TEST(BodyOverlapTest, QueryAgreesWithLoopOverTriangles) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> xy(0.0, 10.0);
  std::uniform_real_distribution<double> z(0.0, 6.0);
  std::uniform_real_distribution<double> size(-1.5, 1.5);
  TriangleMesh mesh;
  for (int i = 0; i < 300; ++i) {
    const Vec3 p(xy(rng), xy(rng), z(rng));
    mesh.AddTriangle(p, p + Vec3(size(rng), size(rng), size(rng)), p + Vec3(size(rng), size(rng), size(rng)));
  }
  // A ground surface of small tiles at z = 0.02.
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) mesh.Append(HorizontalQuad(i + 0.5, j + 0.5, 0.02, 0.5));
  }
  const RayCaster caster(mesh);

  const OverlapOptions with_ground{.ground_tolerance_m = -1};
  const OverlapOptions default_options;
  int overlapping = 0;
  for (int k = 0; k < 2000; ++k) {
    const bool explorer = k % 2 == 0;
    const VerticalCylinder body{.center_m = Vec3(xy(rng), xy(rng), k % 5 == 0 ? 0.1 : z(rng)),
                                .radius_m = explorer ? 0.63 : 0.32,
                                .half_height_m = explorer ? 0.16 : 0.08};
    for (const OverlapOptions& options : {default_options, with_ground}) {
      bool want = false;
      for (std::uint32_t t = 0; t < mesh.TriangleCount() && !want; ++t) {
        const Vec3 a = mesh.Vertex(t, 0), b = mesh.Vertex(t, 1), c = mesh.Vertex(t, 2);
        const bool ground = options.ground_tolerance_m >= 0 &&
                            std::max({std::abs(a.z()), std::abs(b.z()), std::abs(c.z())}) <= options.ground_tolerance_m;
        want = !ground && TriangleTouchesVerticalCylinder(a, b, c, body.center_m, body.radius_m, body.half_height_m);
      }
      EXPECT_EQ(caster.Overlaps(body, options), want) << "body at " << body.center_m.transpose();
      overlapping += want ? 1 : 0;
    }
  }
  EXPECT_GT(overlapping, 400);
  EXPECT_LT(overlapping, 3600);
}

}  // namespace
}  // namespace si
