#pragma once
// RACER-like space decomposition: the frontier map's grid is cut into coarse cells (about 5 m); the cells
// that contain in-scope voxels are the units of work that vehicles own. Ownership is a table of claims
// (owner, stamp, initiator) merged by the larger (stamp, initiator), so that concurrent re-balances
// still leave exactly one owner per cell.

#include <cstdint>
#include <vector>

#include "core/math.h"
#include "peers/frontier_map.h"
#include "peers/peer_messages.h"

namespace si::peers {

struct RacerCellsConfig {
  double cell_size_m = 5.0;
  double rebalance_period_s = 5.0;
};

class CellGrid {
 public:
  CellGrid(const FrontierMap& map, double cell_size_m);

  [[nodiscard]] std::size_t size() const { return centers_m_.size(); }
  [[nodiscard]] const Vec3& Center(std::size_t cell) const { return centers_m_[cell]; }
  // The cell of a map voxel, or -1 when it is in no cell (out of scope).
  [[nodiscard]] int CellOf(const VoxelIndex& v) const;
  [[nodiscard]] int InScopeVoxels(std::size_t cell) const { return in_scope_[cell]; }
  // Remaining work per cell: active frontier voxels, plus every in-scope voxel of a cell that nothing
  // has been seen in yet.
  [[nodiscard]] std::vector<double> Work(const FrontierMap& map) const;

 private:
  // The coarse block of an own-map voxel (on the shared frame), or -1 outside it.
  [[nodiscard]] int Block(const VoxelIndex& own) const;

  int cell_voxels_ = 5;
  VoxelIndex offset_{0, 0, 0};  // own map index + this = the shared frame's
  VoxelIndex cell_dims_;
  std::vector<int> cell_of_block_;  // block (coarse index) -> cell or -1
  std::vector<Vec3> centers_m_;
  std::vector<int> in_scope_;
};

// Initial split that every vehicle computes alike from the roster: cells in index order (x fastest in
// blocks of z, y, x), cut into `vehicles` contiguous runs of about equal count.
std::vector<std::uint16_t> InitialOwners(std::size_t cells, std::size_t vehicles);

// The pairwise re-balance ("a small assignment solve"): the cells `cells` of vehicles a and b are split
// so that each gets about half of the work, and a gets those relatively nearest to it: ordered by
// |c - a| - |c - b| (then cell index), a takes the prefix until its work reaches half the total. For two
// vehicles and a balanced split this ordering minimises the summed distance. Returns true for a's cells.
std::vector<bool> BalancePair(const std::vector<std::size_t>& cells, const std::vector<Vec3>& centers_m,
                              const std::vector<double>& work, const Vec3& a_m, const Vec3& b_m);

// The claim table.
class Ownership {
 public:
  Ownership() = default;
  explicit Ownership(const std::vector<std::uint16_t>& owners);
  [[nodiscard]] std::uint16_t Owner(std::size_t cell) const { return claims_[cell].owner; }
  [[nodiscard]] std::size_t size() const { return claims_.size(); }
  [[nodiscard]] std::uint32_t MaxStamp() const { return max_stamp_; }
  // Applies a claim if it wins over the current one; returns true if it did.
  bool Merge(const msg::CellClaim& claim);

 private:
  std::vector<msg::CellClaim> claims_;
  std::uint32_t max_stamp_ = 0;
};

}  // namespace si::peers
