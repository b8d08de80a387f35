#include "peers/racer_cells.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace si::peers {

CellGrid::CellGrid(const FrontierMap& map, double cell_size_m) {
  cell_voxels_ = std::max(1, static_cast<int>(std::lround(cell_size_m / map.voxel_size_m())));
  // Cells on the shared frame (the boxes' grid), so that every vehicle numbers them alike.
  offset_ = map.ToShared(VoxelIndex{0, 0, 0});
  const VoxelIndex& s = map.shared_dims();
  cell_dims_ = {(s.x + cell_voxels_ - 1) / cell_voxels_, (s.y + cell_voxels_ - 1) / cell_voxels_,
                (s.z + cell_voxels_ - 1) / cell_voxels_};
  const VoxelIndex& d = map.dims();
  const auto blocks = static_cast<std::size_t>(cell_dims_.x) * static_cast<std::size_t>(cell_dims_.y) *
                      static_cast<std::size_t>(cell_dims_.z);
  std::vector<int> count(blocks, 0);
  std::vector<Vec3> sum(blocks, Vec3::Zero());
  for (int z = 0; z < d.z; ++z) {
    for (int y = 0; y < d.y; ++y) {
      for (int x = 0; x < d.x; ++x) {
        const VoxelIndex v{x, y, z};
        if (!map.InScope(v)) continue;
        const int b_signed = Block(v);
        if (b_signed < 0) continue;
        const auto b = static_cast<std::size_t>(b_signed);
        ++count[b];
        sum[b] += map.Center(v);
      }
    }
  }
  cell_of_block_.assign(blocks, -1);
  for (std::size_t b = 0; b < blocks; ++b) {
    if (count[b] == 0) continue;
    cell_of_block_[b] = static_cast<int>(centers_m_.size());
    centers_m_.push_back(sum[b] / count[b]);
    in_scope_.push_back(count[b]);
  }
}

int CellGrid::Block(const VoxelIndex& own) const {
  const VoxelIndex v = own + offset_;
  if (v.x < 0 || v.y < 0 || v.z < 0) return -1;
  const VoxelIndex c{v.x / cell_voxels_, v.y / cell_voxels_, v.z / cell_voxels_};
  if (c.x >= cell_dims_.x || c.y >= cell_dims_.y || c.z >= cell_dims_.z) return -1;
  return (c.z * cell_dims_.y + c.y) * cell_dims_.x + c.x;
}

int CellGrid::CellOf(const VoxelIndex& v) const {
  const int b = Block(v);
  return b < 0 ? -1 : cell_of_block_[static_cast<std::size_t>(b)];
}

std::vector<double> CellGrid::Work(const FrontierMap& map) const {
  std::vector<double> work(size(), 0.0);
  std::vector<char> touched(size(), 0);
  for (const std::int64_t i : map.frontier()) {
    const int c = CellOf(map.FromLinear(i));
    if (c >= 0) work[static_cast<std::size_t>(c)] += 1.0;
  }
  for (const auto& change : map.log()) {
    const int c = CellOf(map.FromLinear(change.voxel));
    if (c >= 0) touched[static_cast<std::size_t>(c)] = 1;
  }
  for (std::size_t c = 0; c < size(); ++c) {
    if (touched[c] == 0) work[c] += in_scope_[c];
  }
  return work;
}

std::vector<std::uint16_t> InitialOwners(std::size_t cells, std::size_t vehicles) {
  std::vector<std::uint16_t> owners(cells, 0);
  if (vehicles == 0) return owners;
  for (std::size_t c = 0; c < cells; ++c) owners[c] = static_cast<std::uint16_t>(c * vehicles / cells);
  return owners;
}

std::vector<bool> BalancePair(const std::vector<std::size_t>& cells, const std::vector<Vec3>& centers_m,
                              const std::vector<double>& work, const Vec3& a_m, const Vec3& b_m) {
  std::vector<std::size_t> order(cells.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  auto key = [&](std::size_t k) {
    const Vec3& c = centers_m[cells[k]];
    return (c - a_m).norm() - (c - b_m).norm();
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    const double kx = key(x);
    const double ky = key(y);
    if (kx != ky) return kx < ky;
    return cells[x] < cells[y];
  });
  double total = 0.0;
  for (const std::size_t c : cells) total += work[c];
  std::vector<bool> to_a(cells.size(), false);
  double taken = 0.0;
  for (const std::size_t k : order) {
    if (taken >= total / 2) break;
    to_a[k] = true;
    taken += work[cells[k]];
  }
  return to_a;
}

Ownership::Ownership(const std::vector<std::uint16_t>& owners) {
  claims_.resize(owners.size());
  for (std::size_t c = 0; c < owners.size(); ++c) {
    claims_[c] = msg::CellClaim{static_cast<std::uint32_t>(c), 0, owners[c], 0};
  }
}

bool Ownership::Merge(const msg::CellClaim& claim) {
  if (claim.cell >= claims_.size()) return false;
  msg::CellClaim& current = claims_[claim.cell];
  const bool wins =
      claim.stamp > current.stamp || (claim.stamp == current.stamp && claim.initiator > current.initiator);
  if (!wins) return false;
  current = claim;
  max_stamp_ = std::max(max_stamp_, claim.stamp);
  return true;
}

}  // namespace si::peers
