#include "world/mesh_io.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "test_util.h"

namespace si {
namespace {

TriangleMesh TwoTriangles() {
  TriangleMesh mesh;
  mesh.AddTriangle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0));
  mesh.AddTriangle(Vec3(1, 0, 0), Vec3(1, 1, 0.5), Vec3(0, 1, 0));
  return mesh;
}

TEST(StlTest, BinaryRoundTripKeepsEveryVertex) {
  const TriangleMesh mesh = TwoTriangles();
  const std::string bytes = EncodeBinaryStl(mesh);
  ASSERT_EQ(bytes.size(), 84u + 2 * 50u);
  auto loaded = ParseStl(bytes, "mem.stl");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(*loaded, mesh);
}

TEST(StlTest, BinaryFileStartingWithSolidIsStillBinary) {
  std::string bytes = EncodeBinaryStl(TwoTriangles());
  std::memcpy(bytes.data(), "solid exported by a CAD tool", 28);
  auto loaded = ParseStl(bytes, "cad.stl");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->TriangleCount(), 2u);
}

TEST(StlTest, TruncatedBinaryNamesCountAndSize) {
  std::string bytes = EncodeBinaryStl(TwoTriangles());
  bytes.resize(bytes.size() - 7);
  auto loaded = ParseStl(bytes, "cut.stl");
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().message.find("cut.stl"), std::string::npos);
  EXPECT_NE(loaded.error().message.find("2 triangles"), std::string::npos);
  EXPECT_NE(loaded.error().message.find("truncated"), std::string::npos);
}

TEST(StlTest, OversizedBinaryIsAnError) {
  std::string bytes = EncodeBinaryStl(TwoTriangles());
  bytes.append(13, '\0');
  auto loaded = ParseStl(bytes, "big.stl");
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().message.find("extra bytes"), std::string::npos);
}

TEST(StlTest, HugeCountDoesNotAllocate) {
  std::string bytes(84, '\0');
  const std::uint32_t count = 0xffffffffu;
  std::memcpy(bytes.data() + 80, &count, 4);
  auto loaded = ParseStl(bytes, "liar.stl");
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().message.find("4294967295 triangles"), std::string::npos);
}

TEST(StlTest, TooShortIsAnError) {
  auto loaded = ParseStl("abc", "short.stl");
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().message.find("too short"), std::string::npos);
}

TEST(StlTest, NanVertexInBinaryNamesOffset) {
  std::string bytes = EncodeBinaryStl(TwoTriangles());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(bytes.data() + 84 + 50 + 12 + 12 + 4, &nan, 4);  // triangle 1, corner 1 (starts at 158), y
  auto loaded = ParseStl(bytes, "nan.stl");
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().message.find("byte offset 158"), std::string::npos) << loaded.error().message;
  EXPECT_NE(loaded.error().message.find("triangle 1"), std::string::npos);
}

constexpr const char* kAsciiStl = R"(solid part one
  facet normal 0 0 1
    outer loop
      vertex 0 0 0
      vertex 1 0 0
      vertex 0 1 0
    endloop
  endfacet
endsolid part one
solid second
  facet normal 0 0 -1
    outer loop
      vertex 0 0 2
      vertex 0 1 2
      vertex 1.5e0 0 2
    endloop
  endfacet
endsolid
)";

TEST(StlTest, AsciiWithTwoSolids) {
  auto loaded = ParseStl(kAsciiStl, "ascii.stl");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->TriangleCount(), 2u);
  EXPECT_EQ(loaded->Vertex(1, 2), Vec3(1.5, 0, 2));
}

TEST(StlTest, AsciiErrorsNameTheLine) {
  std::string text = kAsciiStl;
  text.replace(text.find("vertex 1 0 0"), 12, "vertex 1 nan 0");
  auto loaded = ParseStl(text, "bad.stl");
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().message.find("bad.stl: line 5"), std::string::npos) << loaded.error().message;

  const std::string whole = kAsciiStl;
  auto truncated = ParseStl(whole.substr(0, whole.find("    endloop")), "cut.stl");
  ASSERT_FALSE(truncated.ok());
  EXPECT_NE(truncated.error().message.find("end of the file"), std::string::npos) << truncated.error().message;
}

TEST(ObjTest, PolygonsAreFannedAndIndexFormsAccepted) {
  const char* text =
      "# a quad and a triangle\n"
      "mtllib x.mtl\no quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
      "f 1/1/1 2/1/1 3//1 4\n"
      "f -4 -3 -1\n";
  auto loaded = ParseObj(text, "quad.obj");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->TriangleCount(), 3u);
  EXPECT_EQ(loaded->triangles[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
  EXPECT_EQ(loaded->triangles[1], (std::array<std::uint32_t, 3>{0, 2, 3}));
  EXPECT_EQ(loaded->triangles[2], (std::array<std::uint32_t, 3>{0, 1, 3}));
}

TEST(ObjTest, BadInputNamesTheLine) {
  auto out_of_range = ParseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "a.obj");
  ASSERT_FALSE(out_of_range.ok());
  EXPECT_NE(out_of_range.error().message.find("a.obj: line 4"), std::string::npos) << out_of_range.error().message;

  auto zero_index = ParseObj("v 0 0 0\nf 0 1 1\n", "b.obj");
  ASSERT_FALSE(zero_index.ok());
  EXPECT_NE(zero_index.error().message.find("line 2"), std::string::npos);

  auto nan = ParseObj("v 0 nan 0\n", "c.obj");
  ASSERT_FALSE(nan.ok());
  EXPECT_NE(nan.error().message.find("line 1"), std::string::npos);

  auto two_corners = ParseObj("v 0 0 0\nv 1 0 0\nf 1 2\n", "d.obj");
  ASSERT_FALSE(two_corners.ok());
  EXPECT_NE(two_corners.error().message.find("at least 3"), std::string::npos);

  auto unknown = ParseObj("v 0 0 0\nbogus 1\n", "e.obj");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("unknown OBJ statement 'bogus'"), std::string::npos);
}

TEST(MeshFilesTest, LoadByExtensionAndMissingFile) {
  testing::TempDir dir;
  const auto stl = dir.Write("part.STL", EncodeBinaryStl(TwoTriangles()));
  const auto obj = dir.Write("part.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  auto a = LoadMesh(stl);
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_EQ(a->TriangleCount(), 2u);
  auto b = LoadMesh(obj);
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_EQ(b->TriangleCount(), 1u);

  auto missing = LoadMesh(dir / "nope.stl");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("nope.stl: file not found"), std::string::npos);
  auto wrong = LoadMesh(dir.Write("part.ply", "ply"));
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.error().message.find("unknown mesh format"), std::string::npos);
}

TEST(MeshTest, AppendShiftsIndicesAndTransformApplies) {
  TriangleMesh a = TwoTriangles();
  TriangleMesh b = TwoTriangles().Transformed(RotationZ(kPi / 2), Vec3(10, 0, 0), Vec3(2, 2, 2));
  EXPECT_TRUE(b.Vertex(0, 1).isApprox(Vec3(10, 2, 0), 1e-6));  // (1,0,0) scaled 2, turned 90° about z
  a.Append(b);
  ASSERT_EQ(a.TriangleCount(), 4u);
  EXPECT_EQ(a.triangles[2][0], 6u);
  EXPECT_TRUE(a.Validate("merged").ok());
  a.triangles.push_back({0, 1, 99});
  auto status = a.Validate("merged");
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("vertex 99"), std::string::npos);
}

TEST(MeshTest, AxisAlignedBoxIsClosedAndWoundOutward) {
  TriangleMesh mesh;
  mesh.AddAxisAlignedBox(Vec3(1, 2, 3), Vec3(4, 6, 8));
  ASSERT_EQ(mesh.TriangleCount(), 12u);
  const Vec3 centre(2.5, 4, 5.5);
  double area = 0.0;
  for (std::uint32_t t = 0; t < 12; ++t) {
    const Vec3 a = mesh.Vertex(t, 0), b = mesh.Vertex(t, 1), c = mesh.Vertex(t, 2);
    const Vec3 n = (b - a).cross(c - a);
    EXPECT_GT(n.dot((a + b + c) / 3 - centre), 0.0) << "triangle " << t;
    area += 0.5 * n.norm();
  }
  EXPECT_NEAR(area, 2 * (3 * 4 + 3 * 5 + 4 * 5), 1e-9);  // 2(ab + ac + bc) for sides 3, 4, 5
  EXPECT_EQ(mesh.Bounds().min_m, Vec3(1, 2, 3));
  EXPECT_EQ(mesh.Bounds().max_m, Vec3(4, 6, 8));
}

}  // namespace
}  // namespace si
