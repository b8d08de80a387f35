// What a cyclops drone knows of the lattice: the cells its lidar blocks and sees (points, rays and,
// ours, silent rays), and what it hears of the lattice, the blocked lists and the seen cells.

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "cyclops/cyclops_planner.h"

namespace si::cyclops {
namespace {

std::int64_t VoxelKey(const Vec3& p_m, double voxel_m) {
  const auto q = [&](double v) { return static_cast<std::int64_t>(std::floor(v / voxel_m)) + (1 << 20); };
  return q(p_m.x()) | (q(p_m.y()) << 21) | (q(p_m.z()) << 42);
}

Vec3 VoxelCentre(std::int64_t key, double voxel_m) {
  const auto axis = [&](int shift) {
    return (static_cast<double>((key >> shift) & ((1 << 21) - 1)) - (1 << 20) + 0.5) * voxel_m;
  };
  return {axis(0), axis(21), axis(42)};
}

}  // namespace

void CyclopsVehiclePlanner::AdoptLattice(const LatticeDef& def) {
  lattice_ = def;
  blocked_.assign(static_cast<std::size_t>(def.Count()), 0);
  seen_.assign(static_cast<std::size_t>(def.Count()), 0);
  for (const auto& [d, cells] : early_lists_) Block(d, cells);
  for (const auto& [d, cells] : early_seen_) MarkSeen(d, cells);
  early_lists_.clear();
  early_seen_.clear();
}

void CyclopsVehiclePlanner::MarkSeen(int cell) {
  if (seen_[cell] != 0) return;
  seen_[cell] = 1;
  seen_cells_.push_back(static_cast<std::uint32_t>(cell));
}

std::optional<int> CyclopsVehiclePlanner::OwnCell(const LatticeDef& def, std::uint32_t cell) const {
  if (static_cast<int>(cell) >= def.Count()) return std::nullopt;
  // Another lattice (a drone that never heard the GCS): through the cell's centre.
  return def == *lattice_ ? std::optional<int>(static_cast<int>(cell))
                          : lattice_->CellOf(def.Centre(static_cast<int>(cell)));
}

void CyclopsVehiclePlanner::MarkSeen(const LatticeDef& def, const std::vector<std::uint32_t>& cells) {
  if (!lattice_) {
    early_seen_.emplace_back(def, cells);
    return;
  }
  for (const std::uint32_t c : cells) {
    if (const std::optional<int> mine = OwnCell(def, c)) MarkSeen(*mine);
  }
}

void CyclopsVehiclePlanner::Block(const LatticeDef& def, const std::vector<std::uint32_t>& cells) {
  if (!lattice_) {
    early_lists_.emplace_back(def, cells);
    return;
  }
  for (const std::uint32_t c : cells) {
    const std::optional<int> mine = OwnCell(def, c);
    if (!mine || blocked_[*mine] != 0) continue;
    blocked_[*mine] = 1;
    blocked_cells_.push_back(static_cast<std::uint32_t>(*mine));
  }
}

void CyclopsVehiclePlanner::ReadInbox(const sim::Observation& obs) {
  for (const auto& m : obs.inbox) {
    if (const auto* p = m.payload.As<msg::Position>()) {
      peers_[m.from] = {p->position_m, obs.time_s};
    } else if (const auto* l = m.payload.As<msg::Lattice>()) {
      gcs_m_ = l->gcs_position_m;
      if (!lattice_) AdoptLattice(l->def);
    } else if (const auto* b = m.payload.As<msg::BlockedList>()) {
      Block(b->def, b->cells);
      MarkSeen(b->def, b->seen_cells);
    } else if (const auto* e = m.payload.As<msg::EscapeMap>()) {
      escape_.Merge(*e);
    }
  }
}

void CyclopsVehiclePlanner::Integrate(const sim::Observation& obs) {
  if (!lattice_) return;
  for (const auto& scan : obs.scans) {
    escape_.AddScan(scan.origin_W_m, scan.points_W_m, start_m_->z() + config_.escape_ground_margin_m);
    AddSilentRays(scan);
    if (config_.unseen_blocks) {
      // Every cell a ray crosses before the cell of its return, sampled at a third of a cell.
      const double step_m = lattice_->grid_m / 3.0;
      if (const auto own = lattice_->CellOf(scan.origin_W_m)) MarkSeen(*own);
      for (const Vec3& p : scan.points_W_m) {
        const Vec3 d = p - scan.origin_W_m;
        const double length = d.norm();
        const std::optional<int> end = lattice_->CellOf(p);
        for (double t = step_m; t < length; t += step_m) {
          const std::optional<int> cell = lattice_->CellOf(scan.origin_W_m + d * (t / length));
          if (cell && cell != end) MarkSeen(*cell);
        }
      }
    }
    for (const Vec3& p : scan.points_W_m) {
      if (p.z() < config_.min_point_z_m) continue;
      const auto block = [&](const std::optional<int>& cell) {
        if (!cell || blocked_[*cell] != 0) return false;
        blocked_[*cell] = 1;
        blocked_cells_.push_back(static_cast<std::uint32_t>(*cell));
        return true;
      };
      // Ours: the cell the point itself is in (a thin part whose coarse voxel is centred in the next cell
      // would leave its own cell open, and the drones fly through cell centres).
      if (config_.block_point_cells && block(lattice_->CellOf(p))) ++changes_since_sent_;
      const std::int64_t key = VoxelKey(p, config_.occupancy_voxel_m);
      if (!occupied_.insert(key).second) continue;
      ++changes_since_sent_;
      block(lattice_->CellOf(VoxelCentre(key, config_.occupancy_voxel_m)));
    }
  }
}

void CyclopsVehiclePlanner::AddSilentRays(const sim::LidarScan& scan) {
  // Ours: open sky returns no point, so without this a column nobody's lidar hit was never known free
  // and drones beside a wall or with nothing around (no ground) never left (random:22, cranes). The
  // lidar is this drone's own sensor; a scan that does not fit its beam pattern gives nothing.
  static const sim::Lidar kOwnLidar;
  if (!config_.silent_rays_free || !kOwnLidar.SilentRays(scan, config_.silent_ray_azimuth_stride, silent_)) return;
  const double from_m = kOwnLidar.config().min_range_m;
  const double to_m = kOwnLidar.config().max_range_m;
  const double step_m = lattice_->grid_m / 3.0;
  for (const Vec3& u : silent_) {
    escape_.AddSilentRay(scan.origin_W_m, u, from_m, to_m);
    if (!config_.unseen_blocks) continue;
    for (double t = step_m; t < to_m; t += step_m) {
      if (const std::optional<int> cell = lattice_->CellOf(scan.origin_W_m + u * t)) MarkSeen(*cell);
    }
  }
}

void CyclopsVehiclePlanner::BuildOverlay(const sim::Observation& obs) {
  // The drones in sight, and (ours) which of them come later in the roster.
  std::vector<Vec3> others;
  std::vector<Vec3> later;
  bool after_me = false;
  std::size_t k = 0;
  static const std::vector<sim::RosterEntry> kNoRoster;
  for (const auto& node : obs.roster != nullptr ? *obs.roster : kNoRoster) {
    if (node.name == name_) after_me = true;
    if (k >= in_sight_.size() || in_sight_[k].first != node.name) continue;
    const Vec3& p = in_sight_[k++].second;
    if (p.z() > config_.overlay_min_z_m) (after_me ? later : others).push_back(p);
  }
  // Ours: stuck for stuck_yield_s (no lattice step toward anything), a drone relaxes the overlay until
  // it is two cells from where it got stuck: the later drones in sight block only their own cells, not
  // their neighbours (drones closer than a cell block each other's every neighbour cell for good: two
  // photographers hovered side by side all mission), and dead ends are not closed (a pocket under a
  // deck whose only way out is a cell with two open edges).
  const int here = lattice_->NearestCell(obs.state.position_m);
  if (!relaxed_from_ && stuck_since_s_ && obs.time_s - *stuck_since_s_ >= config_.stuck_yield_s) relaxed_from_ = here;
  if (relaxed_from_) {
    const CellCoord a = lattice_->Coord(here);
    const CellCoord b = lattice_->Coord(*relaxed_from_);
    int d = 0;
    for (int i = 0; i < 3; ++i) d = std::max(d, std::abs(a[i] - b[i]));
    if (d >= 2) relaxed_from_.reset();
  }
  if (!relaxed_from_) others.insert(others.end(), later.begin(), later.end());
  overlay_ = Overlay(*lattice_, blocked_, others, !relaxed_from_.has_value());
  if (relaxed_from_) {
    for (const Vec3& p : later) overlay_[lattice_->NearestCell(p)] = 1;
  }
  if (config_.unseen_blocks) {  // after the overlay's own rules, which count only blocked cells
    for (std::size_t c = 0; c < overlay_.size(); ++c) {
      if (seen_[c] == 0) overlay_[c] = 1;
    }
  }
}

}  // namespace si::cyclops
