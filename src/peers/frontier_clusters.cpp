#include "peers/frontier_clusters.h"

#include <algorithm>

namespace si::peers {
namespace {

FrontierCluster MakeCluster(std::vector<map::VoxelIndex> voxels) {
  std::sort(voxels.begin(), voxels.end());
  FrontierCluster c;
  c.min = c.max = voxels.front();
  Vec3 sum = Vec3::Zero();
  for (const auto& v : voxels) {
    c.min = {std::min(c.min.x, v.x), std::min(c.min.y, v.y), std::min(c.min.z, v.z)};
    c.max = {std::max(c.max.x, v.x), std::max(c.max.y, v.y), std::max(c.max.z, v.z)};
    sum += Vec3(v.x + 0.5, v.y + 0.5, v.z + 0.5);
  }
  c.centroid_vox = sum / static_cast<double>(voxels.size());
  c.voxels = std::move(voxels);
  return c;
}

void SplitInto(FrontierCluster cluster, const ClusterConfig& config, std::vector<FrontierCluster>& out) {
  const int ext[3] = {cluster.max.x - cluster.min.x + 1, cluster.max.y - cluster.min.y + 1,
                      cluster.max.z - cluster.min.z + 1};
  int axis = 0;
  if (ext[1] > ext[axis]) axis = 1;
  if (ext[2] > ext[axis]) axis = 2;
  if (ext[axis] <= config.max_extent_voxels || cluster.voxels.size() < 2) {
    out.push_back(std::move(cluster));
    return;
  }
  auto coord = [axis](const map::VoxelIndex& v) { return axis == 0 ? v.x : (axis == 1 ? v.y : v.z); };
  const int lo = axis == 0 ? cluster.min.x : (axis == 1 ? cluster.min.y : cluster.min.z);
  const int cut = lo + ext[axis] / 2;  // [lo, cut) and [cut, hi]
  std::vector<map::VoxelIndex> a;
  std::vector<map::VoxelIndex> b;
  for (const auto& v : cluster.voxels) (coord(v) < cut ? a : b).push_back(v);
  if (!a.empty()) SplitInto(MakeCluster(std::move(a)), config, out);
  if (!b.empty()) SplitInto(MakeCluster(std::move(b)), config, out);
}

}  // namespace

std::vector<FrontierCluster> ClusterFrontier(std::vector<map::VoxelIndex> frontier, const ClusterConfig& config) {
  std::sort(frontier.begin(), frontier.end());
  frontier.erase(std::unique(frontier.begin(), frontier.end()), frontier.end());
  std::vector<char> taken(frontier.size(), 0);
  auto find = [&](const map::VoxelIndex& v) -> std::ptrdiff_t {
    const auto it = std::lower_bound(frontier.begin(), frontier.end(), v);
    return it != frontier.end() && *it == v ? it - frontier.begin() : -1;
  };
  std::vector<FrontierCluster> out;
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < frontier.size(); ++seed) {
    if (taken[seed] != 0) continue;
    std::vector<map::VoxelIndex> component;
    taken[seed] = 1;
    stack.push_back(seed);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      component.push_back(frontier[i]);
      for (const auto& o : map::AllNeighbours()) {
        const std::ptrdiff_t j = find(frontier[i] + o);
        if (j >= 0 && taken[static_cast<std::size_t>(j)] == 0) {
          taken[static_cast<std::size_t>(j)] = 1;
          stack.push_back(static_cast<std::size_t>(j));
        }
      }
    }
    std::vector<FrontierCluster> parts;
    SplitInto(MakeCluster(std::move(component)), config, parts);
    for (auto& p : parts) {
      if (static_cast<int>(p.voxels.size()) >= config.min_cluster_voxels) out.push_back(std::move(p));
    }
  }
  std::sort(out.begin(), out.end(),
            [](const FrontierCluster& a, const FrontierCluster& b) { return a.voxels.front() < b.voxels.front(); });
  return out;
}

}  // namespace si::peers
