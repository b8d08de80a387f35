#include "search/layer_search.h"

#include <gtest/gtest.h>

#include <numbers>
#include <set>
#include <vector>

#include "search/test_grid.h"

namespace si::search {
namespace {

using testing::ExpectValidPath;
using testing::TestGrid;

const double kSqrt2 = std::numbers::sqrt2;

VoxelPredicate Is(const VoxelIndex& target) {
  return [target](const VoxelIndex& v) { return v == target; };
}

// Every path voxel stays in the layer and each step is one of the metric's in-layer moves.
void ExpectInLayer(const std::vector<VoxelIndex>& path, int layer_z, LayerMetric metric) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_EQ(path[i].z, layer_z) << "voxel " << i;
    if (i == 0) continue;
    const VoxelIndex d = path[i] - path[i - 1];
    if (metric == LayerMetric::kUnitFace4) {
      EXPECT_EQ(std::abs(d.x) + std::abs(d.y), 1) << "step " << i;
    }
  }
}

// A 7 x 5 layer (z = 1 of three) with a wall at x = 3 for y = 0..3; the gap is (3, 4). Layers 0 and 2
// are free, so a search that left the layer would pass under or over the wall.
//   y=4  . . . g . . .
//   y=3  . . . # . . .
//   y=2  . . . # . . .
//   y=1  . s . # . t .
//   y=0  . . . # . . .
TestGrid WallLayer() {
  TestGrid grid(7, 5, 3);
  for (int y = 0; y <= 3; ++y) grid.Block({3, y, 1});
  return grid;
}

TEST(LayerSearchTest, GoesAroundTheWallWithinTheLayer) {
  const TestGrid grid = WallLayer();
  const VoxelIndex start{1, 1, 1};
  const VoxelIndex target{5, 1, 1};

  // Reference BFS: (1,1) -> (3,4) is 2 + 3 face steps, (3,4) -> (5,1) another 2 + 3.
  const LayerSearchResult bfs = NearestInLayer(grid.View(), start, 1, Is(target), {}, LayerSearchConfig::Reference());
  ASSERT_EQ(bfs.status, LayerSearchStatus::kFound);
  EXPECT_EQ(bfs.target, target);
  EXPECT_EQ(bfs.path.size(), 11u);
  EXPECT_DOUBLE_EQ(bfs.length, 10.0);
  ExpectValidPath(bfs.path, grid, start, target, {});
  ExpectInLayer(bfs.path, 1, LayerMetric::kUnitFace4);
  EXPECT_TRUE(testing::Contains(bfs.path, {3, 4, 1}));

  // Paper Dijkstra: each half is 2 diagonal steps and 1 face step, 2 sqrt2 + 1.
  const LayerSearchResult dijkstra = NearestInLayer(grid.View(), start, 1, Is(target), {}, LayerSearchConfig{});
  ASSERT_EQ(dijkstra.status, LayerSearchStatus::kFound);
  EXPECT_EQ(dijkstra.path.size(), 7u);
  EXPECT_NEAR(dijkstra.length, 2 + 4 * kSqrt2, 1e-12);
  ExpectValidPath(dijkstra.path, grid, start, target, {});
  ExpectInLayer(dijkstra.path, 1, LayerMetric::kEuclidean8);
  EXPECT_TRUE(testing::Contains(dijkstra.path, {3, 4, 1}));
}

// Without corner cutting, the diagonals past the wall's end (3, 3) are gone: (1,1) -> (2,4) is
// sqrt2 + 2, then (3,4) and (4,4) one face step each, then (4,4) -> (5,1) sqrt2 + 2: 6 + 2 sqrt2 over
// 9 voxels.
TEST(LayerSearchTest, WithoutCornerCuttingGoesRoundTheWallEnd) {
  const TestGrid grid = WallLayer();
  LayerSearchConfig config;
  config.allow_corner_cutting = false;
  const LayerSearchResult r = NearestInLayer(grid.View(), {1, 1, 1}, 1, Is({5, 1, 1}), {}, config);
  ASSERT_EQ(r.status, LayerSearchStatus::kFound);
  EXPECT_NEAR(r.length, 6 + 2 * kSqrt2, 1e-12);
  EXPECT_EQ(r.path.size(), 9u);
  for (std::size_t k = 1; k < r.path.size(); ++k) {
    const VoxelIndex a = r.path[k - 1];
    const VoxelIndex b = r.path[k];
    EXPECT_FALSE(grid.Blocked({b.x, a.y, 1}) || grid.Blocked({a.x, b.y, 1})) << k;
  }
  EXPECT_TRUE(testing::Contains(r.path, {2, 4, 1}));
  EXPECT_TRUE(testing::Contains(r.path, {4, 4, 1}));
}

TEST(LayerSearchTest, EquallyNearTargetsGoToTheSmallestIndex) {
  // From (3,2) of a free 7 x 5 layer, (1,2), (5,2) and (3,0) are all 2 face steps away; the smallest
  // VoxelIndex (y first) is (3,0). A target 1 diagonal step away, (4,3), beats them all with the paper
  // metric (sqrt2 < 2) but not with BFS (2 steps: a tie, lost to (3,0)).
  const TestGrid grid(7, 5, 1);
  const std::set<VoxelIndex> targets = {{1, 2, 0}, {5, 2, 0}, {3, 0, 0}, {4, 3, 0}};
  const VoxelPredicate is_target = [&](const VoxelIndex& v) { return targets.contains(v); };

  const LayerSearchResult bfs =
      NearestInLayer(grid.View(), {3, 2, 0}, 0, is_target, {}, LayerSearchConfig::Reference());
  ASSERT_EQ(bfs.status, LayerSearchStatus::kFound);
  EXPECT_EQ(bfs.target, (VoxelIndex{3, 0, 0}));
  EXPECT_EQ(bfs.path, (std::vector<VoxelIndex>{{3, 2, 0}, {3, 1, 0}, {3, 0, 0}}));

  const LayerSearchResult dijkstra = NearestInLayer(grid.View(), {3, 2, 0}, 0, is_target, {}, LayerSearchConfig{});
  ASSERT_EQ(dijkstra.status, LayerSearchStatus::kFound);
  EXPECT_EQ(dijkstra.target, (VoxelIndex{4, 3, 0}));
  EXPECT_EQ(dijkstra.path.size(), 2u);
  EXPECT_NEAR(dijkstra.length, kSqrt2, 1e-12);
}

TEST(LayerSearchTest, StartCountsAsACandidate) {
  const TestGrid grid(3, 3, 1);
  const LayerSearchResult result = NearestInLayer(grid.View(), {1, 1, 0}, 0, Is({1, 1, 0}), {}, LayerSearchConfig{});
  ASSERT_EQ(result.status, LayerSearchStatus::kFound);
  EXPECT_EQ(result.path, (std::vector<VoxelIndex>{VoxelIndex{1, 1, 0}}));
  EXPECT_EQ(result.length, 0.0);
  EXPECT_EQ(result.settled, 1);
}

TEST(LayerSearchTest, OtherVehiclesBlockTheLayer) {
  // A vehicle in the gap (3,4) cuts the layer in two.
  const TestGrid grid = WallLayer();
  const std::vector<VoxelIndex> vehicles = {{3, 4, 1}, {2, 4, 1}};
  for (const LayerSearchConfig& config : {LayerSearchConfig{}, LayerSearchConfig::Reference()}) {
    const LayerSearchResult result = NearestInLayer(grid.View(), {1, 1, 1}, 1, Is({5, 1, 1}), vehicles, config);
    EXPECT_EQ(result.status, LayerSearchStatus::kNoTarget);
    EXPECT_TRUE(result.path.empty());
    // The left part, 3 x 5 = 15 voxels, minus the vehicle at (2,4): 14 settled.
    EXPECT_EQ(result.settled, 14);
  }
  // The start is exempt, as in A*.
  const LayerSearchResult out = NearestInLayer(grid.View(), {3, 4, 1}, 1, Is({5, 1, 1}), vehicles, LayerSearchConfig{});
  EXPECT_EQ(out.status, LayerSearchStatus::kFound);
}

TEST(LayerSearchTest, BadStartsAreReported) {
  const TestGrid grid = WallLayer();
  const VoxelPredicate any = [](const VoxelIndex&) { return true; };
  const LayerSearchConfig config;
  EXPECT_EQ(NearestInLayer(grid.View(), {3, 1, 1}, 1, any, {}, config).status, LayerSearchStatus::kStartBlocked);
  EXPECT_EQ(NearestInLayer(grid.View(), {1, 1, 0}, 1, any, {}, config).status, LayerSearchStatus::kStartOutsideLayer);
  EXPECT_EQ(NearestInLayer(grid.View(), {7, 1, 1}, 1, any, {}, config).status, LayerSearchStatus::kStartOutsideLayer);
  EXPECT_NE(std::string(LayerSearchStatusName(LayerSearchStatus::kNoTarget)), "?");
}

TEST(LayerSearchTest, BoundarySearchWalksTheOuterRing) {
  // A free 7 x 5 layer (nothing occupied, so nothing interesting). From (3,2) the ring voxels (3,0) and
  // (3,4) are 2 steps away, the others farther: (3,0) wins the tie. Once the bottom row is visited,
  // (3,4) is next; a start on the ring is its own target.
  const TestGrid grid(7, 5, 2);
  std::set<VoxelIndex> visited;
  const VoxelPredicate is_unvisited = [&](const VoxelIndex& v) { return !visited.contains(v); };
  for (const LayerSearchConfig& config : {LayerSearchConfig{}, LayerSearchConfig::Reference()}) {
    visited.clear();
    LayerSearchResult result = NearestOnLayerBoundary(grid.View(), {3, 2, 1}, 1, is_unvisited, {}, config);
    ASSERT_EQ(result.status, LayerSearchStatus::kFound);
    EXPECT_EQ(result.target, (VoxelIndex{3, 0, 1}));
    EXPECT_EQ(result.path, (std::vector<VoxelIndex>{{3, 2, 1}, {3, 1, 1}, {3, 0, 1}}));

    for (int x = 0; x < 7; ++x) visited.insert({x, 0, 1});
    result = NearestOnLayerBoundary(grid.View(), {3, 2, 1}, 1, is_unvisited, {}, config);
    ASSERT_EQ(result.status, LayerSearchStatus::kFound);
    EXPECT_EQ(result.target, (VoxelIndex{3, 4, 1}));
    EXPECT_DOUBLE_EQ(result.length, 2.0);

    result = NearestOnLayerBoundary(grid.View(), {0, 2, 1}, 1, is_unvisited, {}, config);
    EXPECT_EQ(result.target, (VoxelIndex{0, 2, 1}));
    EXPECT_EQ(result.path.size(), 1u);

    // All 20 ring voxels visited: nothing left.
    for (int x = 0; x < 7; ++x) visited.insert({x, 4, 1});
    for (int y = 0; y < 5; ++y) {
      visited.insert({0, y, 1});
      visited.insert({6, y, 1});
    }
    result = NearestOnLayerBoundary(grid.View(), {3, 2, 1}, 1, is_unvisited, {}, config);
    EXPECT_EQ(result.status, LayerSearchStatus::kNoTarget);
    EXPECT_EQ(result.settled, 35);
  }
  EXPECT_TRUE(OnLayerBoundary(grid.bounds(), {6, 3, 0}));
  EXPECT_FALSE(OnLayerBoundary(grid.bounds(), {5, 3, 0}));
}

TEST(LayerSearchTest, WaitingColumn) {
  // Column (2,2) of a 5 x 5 x 10 grid; the photographer is at z = 6, which is occupied.
  TestGrid grid(5, 5, 10);
  grid.Block({2, 2, 6});
  const GridView view = grid.View();
  EXPECT_EQ(NearestFreeInColumn(view, 2, 2, 8, {}), (VoxelIndex{2, 2, 8}));
  // z = 5 and z = 7 are equally near: the lower one.
  EXPECT_EQ(NearestFreeInColumn(view, 2, 2, 6, {}), (VoxelIndex{2, 2, 5}));
  // Another photographer already waits at z = 5.
  const std::vector<VoxelIndex> waiting = {{2, 2, 5}};
  EXPECT_EQ(NearestFreeInColumn(view, 2, 2, 6, waiting), (VoxelIndex{2, 2, 7}));
  // From above the bounds: the top voxel.
  EXPECT_EQ(NearestFreeInColumn(view, 2, 2, 14, {}), (VoxelIndex{2, 2, 9}));
  // A column outside the bounds, and a full one.
  EXPECT_EQ(NearestFreeInColumn(view, 5, 2, 6, {}), std::nullopt);
  for (int z = 0; z < 10; ++z) grid.Block({1, 1, z});
  EXPECT_EQ(NearestFreeInColumn(view, 1, 1, 3, {}), std::nullopt);
}

}  // namespace
}  // namespace si::search
