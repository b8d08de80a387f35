#pragma once
// A dense box grid for the search tests, with seeded random obstacles, and the checks every returned
// path must pass.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <ostream>
#include <random>
#include <span>
#include <vector>

#include "search/grid.h"

namespace si::map {
// Readable VoxelIndex values in gtest failure messages (found by argument-dependent lookup).
inline void PrintTo(const VoxelIndex& v, std::ostream* os) { *os << "(" << v.x << ", " << v.y << ", " << v.z << ")"; }
}  // namespace si::map

namespace si::search::testing {

class TestGrid {
 public:
  TestGrid(int nx, int ny, int nz)
      : bounds_{{0, 0, 0}, {nx - 1, ny - 1, nz - 1}},
        nx_(nx),
        ny_(ny),
        blocked_(static_cast<std::size_t>(nx * ny * nz), false) {}

  // Each voxel blocked with probability percent / 100, from a fixed generator: the same grid on every
  // platform (the standard distributions are not portable, the raw mt19937 stream is).
  static TestGrid Random(int nx, int ny, int nz, int percent, std::uint32_t seed) {
    TestGrid grid(nx, ny, nz);
    std::mt19937 rng(seed);
    for (std::size_t i = 0; i < grid.blocked_.size(); ++i)
      grid.blocked_[i] = rng() % 100 < static_cast<unsigned>(percent);
    return grid;
  }

  void Block(const VoxelIndex& v) { blocked_[Offset(v)] = true; }
  [[nodiscard]] bool Blocked(const VoxelIndex& v) const { return blocked_[Offset(v)]; }
  [[nodiscard]] const IndexBox& bounds() const { return bounds_; }
  [[nodiscard]] std::size_t Offset(const VoxelIndex& v) const {
    return static_cast<std::size_t>((v.z * ny_ + v.y) * nx_ + v.x);
  }
  [[nodiscard]] std::size_t Size() const { return blocked_.size(); }
  [[nodiscard]] VoxelIndex VoxelAt(std::size_t offset) const {
    const int i = static_cast<int>(offset);
    return {i % nx_, (i / nx_) % ny_, i / (nx_ * ny_)};
  }
  [[nodiscard]] GridView View() const {
    return {bounds_, [this](const VoxelIndex& v) { return Blocked(v); }};
  }

 private:
  IndexBox bounds_;
  int nx_;
  int ny_;
  std::vector<bool> blocked_;
};

inline bool Contains(std::span<const VoxelIndex> voxels, const VoxelIndex& v) {
  for (const VoxelIndex& u : voxels) {
    if (u == v) return true;
  }
  return false;
}

// The path runs start..goal through neighbours (26-connected, or 8-connected in one layer when
// `layer_z` is given), all inside the bounds, none blocked, none a temporary obstacle except the start.
inline void ExpectValidPath(const std::vector<VoxelIndex>& path, const TestGrid& grid, const VoxelIndex& start,
                            const VoxelIndex& goal, std::span<const VoxelIndex> temporary) {
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front(), start);
  EXPECT_EQ(path.back(), goal);
  for (std::size_t i = 0; i < path.size(); ++i) {
    const VoxelIndex& v = path[i];
    ASSERT_TRUE(grid.bounds().Contains(v)) << "voxel " << i << " outside the bounds";
    EXPECT_FALSE(grid.Blocked(v)) << "voxel " << i << " blocked";
    if (i > 0) {
      EXPECT_FALSE(Contains(temporary, v)) << "voxel " << i << " is a temporary obstacle";
      const VoxelIndex d = v - path[i - 1];
      EXPECT_TRUE(std::abs(d.x) <= 1 && std::abs(d.y) <= 1 && std::abs(d.z) <= 1 && !(d == VoxelIndex{}))
          << "voxels " << i - 1 << " and " << i << " are not neighbours";
    }
  }
}

}  // namespace si::search::testing
