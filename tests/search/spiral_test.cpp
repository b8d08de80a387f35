#include "search/spiral.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <vector>

#include "search/test_grid.h"

namespace si::search {
namespace {

int Chebyshev(const VoxelIndex& a, int x, int y) { return std::max(std::abs(a.x - x), std::abs(a.y - y)); }

TEST(SpiralTest, RingsAroundTheCentreInTheFixedOrder) {
  // 5 x 5 layer, centre (2,2): ring 0, then ring 1 from its (1,1) corner counter-clockwise.
  const IndexBox bounds{{0, 0, 0}, {4, 4, 3}};
  const std::vector<VoxelIndex> order = RingOrder(bounds, 2, 2, 2, -1);
  const std::vector<VoxelIndex> first9 = {{2, 2, 2}, {1, 1, 2}, {2, 1, 2}, {3, 1, 2}, {3, 2, 2},
                                          {3, 3, 2}, {2, 3, 2}, {1, 3, 2}, {1, 2, 2}};
  ASSERT_EQ(order.size(), 25u);
  EXPECT_EQ(std::vector<VoxelIndex>(order.begin(), order.begin() + 9), first9);
  // Ring 2 starts at its (0,0) corner and ends next to it at (0,1).
  EXPECT_EQ(order[9], (VoxelIndex{0, 0, 2}));
  EXPECT_EQ(order[24], (VoxelIndex{0, 1, 2}));
}

TEST(SpiralTest, ReferenceStartsAtTheCornerWithClippedRings) {
  // 4 x 3 layer from the (0,0) corner: only the in-bounds quarter of each ring.
  //   ring 1: (1,0) (1,1) (0,1); ring 2: (2,0) (2,1) (2,2) (1,2) (0,2); ring 3: (3,0) (3,1) (3,2).
  const IndexBox bounds{{0, 0, 0}, {3, 2, 5}};
  const std::vector<VoxelIndex> order = EntryCandidates(bounds, 0, {9, 9, -4}, EntryOrderConfig::Reference());
  const std::vector<VoxelIndex> expected = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {2, 1, 0},
                                            {2, 2, 0}, {1, 2, 0}, {0, 2, 0}, {3, 0, 0}, {3, 1, 0}, {3, 2, 0}};
  EXPECT_EQ(order, expected);

  // Rings 0..3 only, on a larger layer: (2*3+1)^2 clipped to the quarter = 4 x 4 = 16 voxels.
  const IndexBox large{{0, 0, 0}, {9, 9, 0}};
  const std::vector<VoxelIndex> limited = EntryCandidates(large, 0, {}, EntryOrderConfig::Reference());
  ASSERT_EQ(limited.size(), 16u);
  for (const VoxelIndex& v : limited) EXPECT_LE(Chebyshev(v, 0, 0), 3);
}

TEST(SpiralTest, PaperStartsAtTheVoxelNearestTheExplorer) {
  // The explorer at (-3, 7) in index units, outside a 6 x 4 layer: the nearest layer voxel is (0, 3).
  const IndexBox bounds{{0, 0, 0}, {5, 3, 2}};
  const std::vector<VoxelIndex> order = EntryCandidates(bounds, 1, {-3, 7, -2}, EntryOrderConfig{});
  ASSERT_EQ(order.size(), 24u);
  EXPECT_EQ(order.front(), (VoxelIndex{0, 3, 1}));
  // Every voxel of the layer once, rings never shrinking.
  const std::set<VoxelIndex> unique(order.begin(), order.end());
  EXPECT_EQ(unique.size(), 24u);
  for (std::size_t i = 0; i < order.size(); ++i) {
    EXPECT_EQ(order[i].z, 1);
    EXPECT_TRUE(bounds.Contains(order[i]));
    if (i > 0) {
      EXPECT_GE(Chebyshev(order[i], 0, 3), Chebyshev(order[i - 1], 0, 3));
    }
  }
}

TEST(SpiralTest, OrderIsDeterministic) {
  const IndexBox bounds{{-4, 2, 0}, {7, 9, 3}};
  EXPECT_EQ(RingOrder(bounds, 3, 1, 5, -1), RingOrder(bounds, 3, 1, 5, -1));
  EXPECT_EQ(RingOrder(bounds, 3, 1, 5, 0), (std::vector<VoxelIndex>{VoxelIndex{1, 5, 3}}));
}

}  // namespace
}  // namespace si::search
