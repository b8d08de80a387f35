#pragma once
// Integer voxel coordinates shared by the maps and the searches, with the 6- and 26-neighbourhoods.

#include <array>
#include <cstdint>
#include <cstdlib>
#include <functional>

namespace si::map {

struct VoxelIndex {
  int x = 0;
  int y = 0;
  int z = 0;

  friend bool operator==(const VoxelIndex&, const VoxelIndex&) = default;
  friend VoxelIndex operator+(const VoxelIndex& a, const VoxelIndex& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend VoxelIndex operator-(const VoxelIndex& a, const VoxelIndex& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  // A strict total order (z, then y, then x) for deterministic containers and tie-breaking.
  friend bool operator<(const VoxelIndex& a, const VoxelIndex& b) {
    if (a.z != b.z) return a.z < b.z;
    if (a.y != b.y) return a.y < b.y;
    return a.x < b.x;
  }
};

inline int ManhattanDistance(const VoxelIndex& a, const VoxelIndex& b) {
  return std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.z - b.z);
}

// The 6 face neighbours' offsets, in a fixed order.
inline const std::array<VoxelIndex, 6>& FaceNeighbours() {
  static const std::array<VoxelIndex, 6> offsets = {
      VoxelIndex{1, 0, 0}, VoxelIndex{-1, 0, 0}, VoxelIndex{0, 1, 0},
      VoxelIndex{0, -1, 0}, VoxelIndex{0, 0, 1}, VoxelIndex{0, 0, -1}};
  return offsets;
}

// The 26 neighbours' offsets, in a fixed order (z, y, x from -1 to 1, without the centre).
inline const std::array<VoxelIndex, 26>& AllNeighbours() {
  static const std::array<VoxelIndex, 26> offsets = [] {
    std::array<VoxelIndex, 26> o{};
    std::size_t k = 0;
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx != 0 || dy != 0 || dz != 0) o[k++] = VoxelIndex{dx, dy, dz};
        }
      }
    }
    return o;
  }();
  return offsets;
}

struct VoxelIndexHash {
  std::size_t operator()(const VoxelIndex& v) const noexcept {
    // Large odd multipliers mix the three coordinates (Teschner et al. spatial hashing).
    const auto x = static_cast<std::uint64_t>(static_cast<std::uint32_t>(v.x)) * 73856093ULL;
    const auto y = static_cast<std::uint64_t>(static_cast<std::uint32_t>(v.y)) * 19349663ULL;
    const auto z = static_cast<std::uint64_t>(static_cast<std::uint32_t>(v.z)) * 83492791ULL;
    return static_cast<std::size_t>(x ^ y ^ z);
  }
};

}  // namespace si::map
