#include "coverage/frontier_probe.h"

#include <array>
#include <cstdint>
#include <deque>
#include <vector>

namespace si::coverage {
namespace {

// What a probe costs besides its path, in metres of flight: the stop, the turn, the scan.
constexpr double kFixedCost_m = 10.0;
constexpr std::array<VoxelIndex, 6> kAxisSteps = {
    {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};

VoxelIndex Add(const VoxelIndex& a, const VoxelIndex& b, int k = 1) {
  return {a.x + k * b.x, a.y + k * b.y, a.z + k * b.z};
}

bool Unseen(const map::VoxelMap& voxels, const VoxelIndex& v) {
  return voxels.Contains(v) && !voxels.IsSeen(v) && !voxels.IsOccupied(v);
}

// A frontier voxel: near a box, with a voxel nobody has seen two steps away along an axis.
bool Frontier(const CoverageMap& map, const VoxelIndex& v) {
  if (!map.NearBox(v)) return false;
  for (const VoxelIndex& s : kAxisSteps) {
    if (Unseen(map.voxels(), Add(v, s, 2))) return true;
  }
  return false;
}

// Unseen voxels near a box in the cube of radius r around v.
int Gain(const CoverageMap& map, const VoxelIndex& v, int r) {
  int n = 0;
  for (int z = v.z - r; z <= v.z + r; ++z) {
    for (int y = v.y - r; y <= v.y + r; ++y) {
      for (int x = v.x - r; x <= v.x + r; ++x) {
        const VoxelIndex u{x, y, z};
        if (Unseen(map.voxels(), u) && map.NearBox(u)) ++n;
      }
    }
  }
  return n;
}

// The flyable voxel the search starts from: the explorer's own, or the nearest flyable one within two.
std::optional<VoxelIndex> StartVoxel(const CoverageMap& map, const Vec3& from_m) {
  VoxelIndex s;
  if (!map.voxels().Locate(from_m, &s)) return {};
  if (map.Flyable(s)) return s;
  for (int r = 1; r <= 2; ++r) {
    for (int z = -r; z <= r; ++z) {
      for (int y = -r; y <= r; ++y) {
        for (int x = -r; x <= r; ++x) {
          const VoxelIndex u{s.x + x, s.y + y, s.z + z};
          if (map.voxels().Contains(u) && map.Flyable(u)) return u;
        }
      }
    }
  }
  return {};
}

bool NearProbed(const Vec3& p, std::span<const Vec3> probed_m, double radius_m) {
  for (const Vec3& q : probed_m) {
    if ((p - q).squaredNorm() < radius_m * radius_m) return true;
  }
  return false;
}

}  // namespace

std::optional<ProbeGoal> NextProbeGoal(const CoverageMap& map, const Vec3& from_m, std::span<const Vec3> probed_m,
                                       const ProbeSearch& search) {
  const std::optional<VoxelIndex> start = StartVoxel(map, from_m);
  if (!start) return {};
  const map::VoxelMap& voxels = map.voxels();
  const VoxelIndex& d = voxels.dims();
  const auto linear = [&](const VoxelIndex& v) {
    return static_cast<std::size_t>(v.x) +
           static_cast<std::size_t>(d.x) * (static_cast<std::size_t>(v.y) + static_cast<std::size_t>(d.y) * v.z);
  };
  // Steps from the start, per voxel reached (0: not reached).
  std::vector<std::uint16_t> depth(voxels.VoxelCount(), 0);
  std::deque<VoxelIndex> queue{*start};
  depth[linear(*start)] = 1;
  std::size_t visited = 0;
  std::size_t candidates = 0;
  std::optional<ProbeGoal> best;
  double best_value = 0.0;
  const double voxel_m = voxels.voxel_size_m();
  while (!queue.empty() && visited < search.max_voxels && candidates < search.max_candidates) {
    const VoxelIndex v = queue.front();
    queue.pop_front();
    ++visited;
    const std::uint16_t dv = depth[linear(v)];
    if (Frontier(map, v) && !NearProbed(voxels.CenterOf(v), probed_m, search.visited_radius_m)) {
      ++candidates;
      const int gain = Gain(map, v, search.gain_radius_voxels);
      const double path_m = voxel_m * (dv - 1);
      // Unseen space shown per metre flown.
      const double value = gain / (path_m + kFixedCost_m);
      if (gain >= search.min_gain_voxels && value > best_value) {
        best_value = value;
        best = ProbeGoal{voxels.CenterOf(v), gain, path_m};
      }
    }
    if (dv == UINT16_MAX) continue;
    for (const VoxelIndex& s : kAxisSteps) {
      const VoxelIndex n = Add(v, s);
      if (!voxels.Contains(n) || depth[linear(n)] != 0) continue;
      if (!map.Flyable(n) || !map.StepFlyable(v, n)) continue;
      depth[linear(n)] = static_cast<std::uint16_t>(dv + 1);
      queue.push_back(n);
    }
  }
  return best;
}

}  // namespace si::coverage
