// The cyclops lattice with numbers worked by hand: its extent, cells, viewpoints and their normals,
// the overlay's rules, the round-robin split and the next cell of a shortest path.

#include "cyclops/lattice.h"

#include <gtest/gtest.h>

namespace si::cyclops {
namespace {

OrientedBox Box(const Vec3& centre, const Vec3& size) {
  OrientedBox b;
  b.center_m = centre;
  b.size_m = size;
  return b;
}

LatticeDef Cube(int nx, int ny, int nz) {
  LatticeDef def;
  def.origin_m = Vec3::Zero();
  def.size = {nx, ny, nz};
  def.grid_m = 1.0;
  return def;
}

std::vector<std::uint8_t> Blocked(const LatticeDef& def, const std::vector<CellCoord>& cells) {
  std::vector<std::uint8_t> b(static_cast<std::size_t>(def.Count()), 0);
  for (const auto& c : cells) b[def.Index(c)] = 1;
  return b;
}

TEST(LatticeTest, WorldBoxOfBoxesAndSpawnsGrownWithItsFloor) {
  // Box x, y in [-5, 5], z in [0, 20]; a spawn at (20, 0, 0.1). Grown by 5: x [-10, 25], y [-10, 10],
  // z from the floor 2 to 25. Cells of 6 m: ceil(35/6) = 6, ceil(20/6) = 4, ceil(23/6) = 4.
  const LatticeDef def = MakeLattice({Box(Vec3(0, 0, 10), Vec3(10, 10, 20))}, {Vec3(20, 0, 0.1)}, 6.0, 5.0, 2.0);
  EXPECT_TRUE(def.origin_m.isApprox(Vec3(-10, -10, 2)));
  EXPECT_EQ(def.size, (CellCoord{6, 4, 4}));
  EXPECT_EQ(def.Count(), 96);
  // (0.5, 0.5, 2.5) lies in cell (1, 1, 0): its centre is (-10 + 9, -10 + 9, 2 + 3).
  const auto cell = def.CellOf(Vec3(0.5, 0.5, 2.5));
  ASSERT_TRUE(cell.has_value());
  EXPECT_EQ(def.Coord(*cell), (CellCoord{1, 1, 0}));
  EXPECT_TRUE(def.Centre(*cell).isApprox(Vec3(-1, -1, 5)));
  EXPECT_FALSE(def.CellOf(Vec3(0, 0, 1.0)).has_value());  // below the floor
  EXPECT_EQ(def.Coord(def.NearestCell(Vec3(100, -100, 0))), (CellCoord{5, 0, 0}));  // clamped
}

TEST(LatticeTest, ViewpointsAreTheFreeFaceNeighboursOfSurfaceCellsWithOneNormalEach) {
  const LatticeDef def = Cube(4, 4, 3);
  // Surface cells A = (1, 1, 1) and B = (2, 2, 1), both inside the box; C = (3, 3, 2) is blocked but
  // outside it, so it has no viewpoints.
  const auto blocked = Blocked(def, {{1, 1, 1}, {2, 2, 1}, {3, 3, 2}});
  const auto views = SurfaceViewpoints(def, blocked, {Box(Vec3(2, 2, 1.5), Vec3(2.2, 2.2, 1.2))});
  // Six around each, two shared: (2, 1, 1) is +x of A and -y of B; (1, 2, 1) is +y of A and -x of B.
  ASSERT_EQ(views.size(), 10u);
  for (std::size_t i = 1; i < views.size(); ++i) EXPECT_LT(views[i - 1].cell, views[i].cell);
  auto normal_at = [&](const CellCoord& c) {
    for (const auto& v : views) {
      if (v.cell == def.Index(c)) return v.normal;
    }
    return Vec3(Vec3::Zero());
  };
  EXPECT_TRUE(normal_at({2, 1, 1}).isApprox(Vec3::UnitX()));  // +x wins over -y
  EXPECT_TRUE(normal_at({1, 2, 1}).isApprox(Vec3::UnitY()));  // +y wins over -x
  EXPECT_TRUE(normal_at({1, 1, 2}).isApprox(Vec3::UnitZ()));
  EXPECT_TRUE(normal_at({1, 1, 0}).isApprox(-Vec3::UnitZ()));
  EXPECT_TRUE(normal_at({0, 1, 1}).isApprox(-Vec3::UnitX()));
  EXPECT_TRUE(normal_at({2, 3, 1}).isApprox(Vec3::UnitY()));
  EXPECT_TRUE(normal_at({3, 2, 1}).isApprox(Vec3::UnitX()));
  EXPECT_TRUE(normal_at({3, 3, 1}).isApprox(Vec3::Zero()));  // next to C only
}

TEST(LatticeTest, OverlayBlocksDronesCellsThenCellsWithTwoOpenEdgesOrFewer) {
  // 3 x 3 x 1 and no drones: the four corners have two edges each and are blocked, nothing else.
  const LatticeDef flat = Cube(3, 3, 1);
  const auto none = Overlay(flat, Blocked(flat, {}), {});
  int count = 0;
  for (const auto b : none) count += b;
  EXPECT_EQ(count, 4);
  EXPECT_EQ(none[flat.Index({0, 0, 0})], 1);
  EXPECT_EQ(none[flat.Index({1, 0, 0})], 0);

  // 5 x 5 x 5, a drone in the middle cell: it and its six neighbours; (2, 2, 0) keeps four open edges.
  const LatticeDef cube = Cube(5, 5, 5);
  const auto over = Overlay(cube, Blocked(cube, {}), {Vec3(2.5, 2.5, 2.5)});
  count = 0;
  for (const auto b : over) count += b;
  EXPECT_EQ(count, 7);
  EXPECT_EQ(over[cube.Index({2, 2, 3})], 1);
  EXPECT_EQ(over[cube.Index({2, 2, 0})], 0);
  EXPECT_EQ(over[cube.Index({1, 1, 2})], 0);

  // Without dead ends (ours, a stuck drone's relaxed overlay): the corners of the flat lattice stay
  // open, the drone's cell and neighbours are still blocked.
  const auto relaxed = Overlay(flat, Blocked(flat, {}), {}, false);
  for (const auto b : relaxed) EXPECT_EQ(b, 0);
  const auto relaxed_cube = Overlay(cube, Blocked(cube, {}), {Vec3(2.5, 2.5, 2.5)}, false);
  count = 0;
  for (const auto b : relaxed_cube) count += b;
  EXPECT_EQ(count, 7);
}

TEST(LatticeTest, RoundRobinTakesTheNearestUntakenViewpointInTurn) {
  std::vector<Viewpoint> views;
  for (int i = 0; i < 6; ++i) views.push_back({i, Vec3(i, 0, 0), Vec3::UnitX()});
  const auto lists = RoundRobinSplit(views, {Vec3(-1, 0, 0), Vec3(6, 0, 0)});
  ASSERT_EQ(lists.size(), 2u);
  EXPECT_EQ(lists[0], (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(lists[1], (std::vector<std::size_t>{5, 4, 3}));
  // Three drones on five viewpoints: 2 + 2 + 1, in roster order.
  views.pop_back();
  const auto three = RoundRobinSplit(views, {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(2, 0, 0)});
  EXPECT_EQ(three[0], (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(three[1], (std::vector<std::size_t>{4, 3}));
  EXPECT_EQ(three[2], (std::vector<std::size_t>{2}));
}

TEST(LatticeTest, NextCellOfAShortestPathAroundBlockedCells) {
  const LatticeDef def = Cube(3, 3, 1);
  const auto blocked = Blocked(def, {{1, 0, 0}});
  // (0,0) -> (2,0) around (1,0): (0,1), (1,1), (2,1), (2,0); the first step is (0,1).
  EXPECT_EQ(NextCell(def, blocked, def.Index({0, 0, 0}), def.Index({2, 0, 0})), def.Index({0, 1, 0}));
  EXPECT_EQ(NextCell(def, blocked, def.Index({0, 0, 0}), def.Index({0, 1, 0})), def.Index({0, 1, 0}));
  EXPECT_EQ(NextCell(def, blocked, def.Index({2, 2, 0}), def.Index({2, 2, 0})), def.Index({2, 2, 0}));
  EXPECT_FALSE(NextCell(def, blocked, def.Index({0, 0, 0}), def.Index({1, 0, 0})).has_value());  // goal blocked
  // (1,1) -> (2,2): via (2,1) or (1,2), both shortest; the lower index, (2,1).
  EXPECT_EQ(NextCell(def, blocked, def.Index({1, 1, 0}), def.Index({2, 2, 0})), def.Index({2, 1, 0}));
  // Walled off: a column of blocked cells between start and goal.
  const auto wall = Blocked(def, {{1, 0, 0}, {1, 1, 0}, {1, 2, 0}});
  EXPECT_FALSE(NextCell(def, wall, def.Index({0, 0, 0}), def.Index({2, 0, 0})).has_value());
  // The start is entered even if blocked (a drone inside an overlay cell still gets out).
  EXPECT_EQ(NextCell(def, blocked, def.Index({1, 0, 0}), def.Index({2, 0, 0})), def.Index({2, 0, 0}));
}

// Toward a goal not reachable (unseen cells count as blocked): the reachable cell nearest to it.
// PathSteps: 4 steps straight along an open 5 x 1 x 1 row; around a blocked cell of a 3 x 3 x 1 layer
// (corner to opposite corner, 4 either way); none through a wall; the two ends may be blocked.
TEST(LatticeTest, PathStepsCountsAShortestPath) {
  const LatticeDef row = Cube(5, 1, 1);
  EXPECT_EQ(PathSteps(row, Blocked(row, {}), row.Index({0, 0, 0}), row.Index({4, 0, 0})), 4);
  EXPECT_EQ(PathSteps(row, Blocked(row, {}), row.Index({2, 0, 0}), row.Index({2, 0, 0})), 0);
  EXPECT_FALSE(PathSteps(row, Blocked(row, {{2, 0, 0}}), row.Index({0, 0, 0}), row.Index({4, 0, 0})).has_value());
  const LatticeDef layer = Cube(3, 3, 1);
  EXPECT_EQ(PathSteps(layer, Blocked(layer, {{1, 1, 0}}), layer.Index({0, 0, 0}), layer.Index({2, 2, 0})), 4);
  const auto ends = Blocked(row, {{0, 0, 0}, {4, 0, 0}});
  EXPECT_EQ(PathSteps(row, ends, row.Index({0, 0, 0}), row.Index({4, 0, 0})), 4);
}

TEST(LatticeTest, NearestReachableCellToAnUnreachableGoal) {
  const LatticeDef def = Cube(4, 3, 1);
  // Column x = 2 closed: from (0,0) the goal (3,1) is cut off; of the reachable cells (x <= 1) the
  // nearest centre to it is (1,1), 2 cells away.
  const auto wall = Blocked(def, {{2, 0, 0}, {2, 1, 0}, {2, 2, 0}});
  EXPECT_EQ(NearestReachableCell(def, wall, def.Index({0, 0, 0}), def.Index({3, 1, 0})), def.Index({1, 1, 0}));
  // Already the nearest: the start itself.
  EXPECT_EQ(NearestReachableCell(def, wall, def.Index({1, 1, 0}), def.Index({3, 1, 0})), def.Index({1, 1, 0}));
  // Reachable: the goal.
  EXPECT_EQ(NearestReachableCell(def, Blocked(def, {}), def.Index({0, 0, 0}), def.Index({3, 1, 0})),
            def.Index({3, 1, 0}));
  // Ties: with (1,1) closed too, (1,0) and (1,2) are equally near the goal; the lower index, (1,0).
  const auto pocket = Blocked(def, {{2, 0, 0}, {2, 1, 0}, {2, 2, 0}, {1, 1, 0}});
  EXPECT_EQ(NearestReachableCell(def, pocket, def.Index({0, 1, 0}), def.Index({3, 1, 0})), def.Index({1, 0, 0}));
}

}  // namespace
}  // namespace si::cyclops
