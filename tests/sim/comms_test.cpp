#include "sim/comms.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace si::sim
