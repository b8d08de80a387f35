#include "sim/comms.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "test_worlds.h"

namespace si::sim {
namespace {

TEST(CommsTest, AntennaPointsKeepTheLowestAboveGround) {
  const auto points = AntennaPoints(Vec3(1, 2, 0.15), 0.2);
  EXPECT_EQ(points[0], Vec3(1.2, 2, 0.15));
  EXPECT_EQ(points[4], Vec3(1, 2, 0.35));
  EXPECT_DOUBLE_EQ(points[5].z(), 0.1);  // 0.15 - 0.2 would be below ground
}

TEST(CommsTest, SegmentAgainstCylinder) {
  const VerticalCylinder body{Vec3(0, 0, 5), 0.5, 0.2};
  EXPECT_TRUE(SegmentTouchesCylinder({Vec3(-3, 0, 5), Vec3(3, 0, 5)}, body));
  EXPECT_TRUE(SegmentTouchesCylinder({Vec3(-3, 0.49, 5.19), Vec3(3, 0.49, 5.19)}, body));
  EXPECT_FALSE(SegmentTouchesCylinder({Vec3(-3, 0.51, 5), Vec3(3, 0.51, 5)}, body));
  EXPECT_FALSE(SegmentTouchesCylinder({Vec3(-3, 0, 5.21), Vec3(3, 0, 5.21)}, body));
  EXPECT_TRUE(SegmentTouchesCylinder({Vec3(0, 0, 0), Vec3(0, 0, 10)}, body));                // through the axis
  EXPECT_FALSE(SegmentTouchesCylinder({Vec3(-3, 0, 5), Vec3(-1, 0, 5)}, body));              // stops short
  EXPECT_FALSE(SegmentTouchesCylinder({Vec3(0, 0, 5), Vec3(0, 0, 6)}, VerticalCylinder{}));  // radius 0
}

TEST(CommsTest, WallBlocksAndGoingAroundRestores) {
  TriangleMesh mesh;
  mesh.AddAxisAlignedBox(Vec3(10, -10, 0), Vec3(11, 10, 10));
  const RayCaster caster(mesh);
  Topology topology;
  std::vector<CommNode> nodes = {{Vec3(0, 0, 5), 0.2, true, {}}, {Vec3(20, 0, 5), 0.1, true, {}}};
  topology.Update(caster, nodes, false);
  EXPECT_FALSE(topology.Linked(0, 1));
  nodes[1].position_m = Vec3(20, 0, 16);  // high enough that the top antennas see over the wall
  topology.Update(caster, nodes, false);
  EXPECT_TRUE(topology.Linked(0, 1));
  nodes[1].position_m = Vec3(20, 25, 5);  // beyond the end of the wall
  topology.Update(caster, nodes, false);
  EXPECT_TRUE(topology.Linked(1, 0));
  EXPECT_EQ(topology.Pairs().size(), 1u);
}

TEST(CommsTest, VehiclesBlockAndDeadNodesNeverLink) {
  const RayCaster caster(TriangleMesh{});
  Topology topology;
  // A big body exactly between the two nodes blocks all 36 segments.
  std::vector<CommNode> nodes = {{Vec3(0, 0, 5), 0.1, true, {}},
                                 {Vec3(10, 0, 5), 0.1, true, {}},
                                 {Vec3(5, 0, 5), 0.1, true, VerticalCylinder{Vec3(5, 0, 5), 1.0, 1.0}}};
  topology.Update(caster, nodes, false);
  EXPECT_FALSE(topology.Linked(0, 1));
  EXPECT_TRUE(topology.Linked(0, 2));
  nodes[2].alive = false;  // a dead vehicle neither talks nor blocks
  topology.Update(caster, nodes, false);
  EXPECT_TRUE(topology.Linked(0, 1));
  EXPECT_FALSE(topology.Linked(0, 2));
  topology.Update(caster, nodes, true);  // unlimited: still only alive nodes
  EXPECT_FALSE(topology.Linked(1, 2));
  EXPECT_TRUE(topology.Linked(0, 1));
}

// The rule, written plainly: linked if any of the 36 antenna segments is clear of the mesh and of every
// other alive node's body. Topology::Update must agree with it at every update, whatever it tried
// before (it reorders and batches the segments and keeps hints from the last update).
bool LinkedByTheRule(const RayCaster& caster, const std::vector<CommNode>& nodes, std::size_t i, std::size_t j) {
  if (!nodes[i].alive || !nodes[j].alive) return false;
  for (const Vec3& a : AntennaPoints(nodes[i].position_m, nodes[i].antenna_offset_m)) {
    for (const Vec3& b : AntennaPoints(nodes[j].position_m, nodes[j].antenna_offset_m)) {
      const Segment segment{a, b};
      bool blocked = caster.Occluded(segment);
      for (std::size_t k = 0; k < nodes.size() && !blocked; ++k) {
        if (k != i && k != j && nodes[k].alive) blocked = SegmentTouchesCylinder(segment, nodes[k].body);
      }
      if (!blocked) return true;
    }
  }
  return false;
}

TEST(CommsTest, UpdatesAgreeWithThePlainRuleAsNodesMoveAmongWallsAndEachOther) {
  TriangleMesh mesh;
  mesh.AddAxisAlignedBox(Vec3(-2, -8, 0), Vec3(2, 8, 12));  // a wall
  mesh.AddAxisAlignedBox(Vec3(8, 4, 0), Vec3(10, 6, 20));   // a column
  const RayCaster caster(mesh);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> xy(-20.0, 20.0);
  std::uniform_real_distribution<double> z(0.5, 18.0);
  std::uniform_real_distribution<double> step(-1.5, 1.5);
  std::vector<CommNode> nodes(7);
  for (auto& n : nodes) {
    n.position_m = Vec3(xy(rng), xy(rng), z(rng));
    n.antenna_offset_m = 0.2;
    n.body = VerticalCylinder{n.position_m, 0.63, 0.16};
  }
  Topology topology;
  int linked = 0;
  int blocked = 0;
  for (int update = 0; update < 300; ++update) {
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      CommNode& n = nodes[k];
      n.position_m += Vec3(step(rng), step(rng), step(rng));
      n.position_m.z() = std::clamp(n.position_m.z(), 0.3, 18.0);
      n.body.center_m = n.position_m;
      n.alive = !(k == 3 && update >= 150);  // one node dies halfway
    }
    topology.Update(caster, nodes, false);
    if (update % 50 == 25) topology.Cut(0, 1);  // a fault cut lasts until the next update
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      for (std::size_t j = i + 1; j < nodes.size(); ++j) {
        const bool expected = !(update % 50 == 25 && i == 0 && j == 1) && LinkedByTheRule(caster, nodes, i, j);
        ASSERT_EQ(topology.Linked(i, j), expected) << "update " << update << ", pair " << i << "-" << j;
        ASSERT_EQ(topology.Linked(j, i), expected);
        ++(expected ? linked : blocked);
      }
    }
  }
  EXPECT_GT(linked, 1000);  // both outcomes are exercised
  EXPECT_GT(blocked, 300);
}

}  // namespace
}  // namespace si::sim
