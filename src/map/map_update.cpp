#include "map/map_update.h"

#include <limits>

#include "core/check.h"

namespace si::map {

MapSet::MapSet(const VoxelMapConfig& config) : config_(config), global_(VoxelMap::Global(config)) {}

std::uint16_t MapSet::AddSubmap(const OrientedBox& box, int axis, bool reversed) {
  SI_CHECK(MapCount() < std::numeric_limits<std::uint16_t>::max(), "too many submaps for a uint16 map id");
  submaps_.emplace_back(box, axis, reversed, config_);
  return static_cast<std::uint16_t>(submaps_.size());
}

std::uint16_t MapSet::AddSubmap(const OrientedBox& box, bool reversed) {
  return AddSubmap(box, PrincipalAxis(box), reversed);
}

const Submap& MapSet::submap(std::uint16_t id) const {
  SI_CHECK(id >= 1 && id < MapCount(), "no submap with this id");
  return submaps_[id - 1u];
}

Submap& MapSet::submap(std::uint16_t id) {
  SI_CHECK(id >= 1 && id < MapCount(), "no submap with this id");
  return submaps_[id - 1u];
}

const VoxelMap& MapSet::map(std::uint16_t id) const { return id == kGlobalMapId ? global_ : submap(id).map(); }

VoxelMap& MapSet::map(std::uint16_t id) { return id == kGlobalMapId ? global_ : submap(id).map(); }

ScanInsertStats MapSet::InsertScan(std::span<const Vec3> points_W, const Vec3& own_position_W,
                                   std::span<const Vec3> other_vehicles_W, std::vector<MapVoxel>* newly_occupied) {
  ScanInsertStats stats;
  for (const Vec3& p : points_W) {
    if (IsNearVehicle(p, own_position_W, other_vehicles_W, config_)) {
      ++stats.points_near_vehicles;
      continue;
    }
    bool inside_any = false;
    const auto insert = [&](std::uint16_t id, VoxelMap& m) {
      if (!m.InWorldBounds(p)) return;  // the cheap test first: most points miss most submaps
      std::array<VoxelIndex, 8> hits;
      const int n = m.HitVoxels(p, hits);
      if (n > 0) inside_any = true;
      for (int i = 0; i < n; ++i) {
        const VoxelIndex& v = hits[static_cast<std::size_t>(i)];
        if (!m.MarkOccupied(v)) continue;
        ++stats.newly_occupied;
        if (newly_occupied != nullptr) newly_occupied->push_back({id, v});
      }
    };
    insert(kGlobalMapId, global_);
    std::uint16_t id = kGlobalMapId;
    for (Submap& submap : submaps_) insert(++id, submap.map());
    if (!inside_any) ++stats.points_outside;
  }
  return stats;
}

std::size_t MapSet::CarveScan(std::span<const Vec3> points_W, const Vec3& origin_W, std::uint16_t map_id,
                              std::vector<MapVoxel>* newly_seen) {
  VoxelMap& m = map(map_id);
  std::vector<VoxelIndex> seen;
  m.CarveScan(origin_W, points_W, &seen);
  if (newly_seen != nullptr) {
    newly_seen->reserve(newly_seen->size() + seen.size());
    for (const VoxelIndex& v : seen) newly_seen->push_back({map_id, v, VoxelEvent::kSeenFree});
  }
  return seen.size();
}

std::size_t MapUpdate::VoxelCount() const {
  std::size_t count = 0;
  for (const auto& section : sections) count += section.voxels.size();
  return count;
}

std::size_t MapUpdate::EncodedSizeBytes() const {
  return kMapUpdateHeaderBytes + sections.size() * kMapUpdateSectionHeaderBytes + VoxelCount() * kMapUpdateVoxelBytes;
}

bool MapUpdate::Apply(MapSet& maps) const {
  bool complete = true;
  for (const auto& section : sections) {
    if (section.map_id >= maps.MapCount()) {
      complete = false;
      continue;
    }
    VoxelMap& m = maps.map(section.map_id);
    for (const VoxelIndex& v : section.voxels) {
      SI_CHECK(m.Contains(v), "map update voxel outside the follower's map: map configs differ");
      if (section.event == VoxelEvent::kOccupied) {
        static_cast<void>(m.MarkOccupied(v));
      } else {
        static_cast<void>(m.MarkSeen(v));
      }
    }
  }
  return complete;
}

void MapShareTracker::Record(std::span<const MapVoxel> newly_occupied) {
  SI_CHECK(log_.size() + newly_occupied.size() <= std::numeric_limits<std::uint32_t>::max(),
           "map share log longer than a uint32 position");
  log_.insert(log_.end(), newly_occupied.begin(), newly_occupied.end());
}

std::uint32_t MapShareTracker::Acknowledged(std::string_view follower) const {
  const auto it = acknowledged_.find(follower);
  return it == acknowledged_.end() ? 0 : it->second;
}

std::optional<MapUpdate> MapShareTracker::MakeUpdate(std::string_view follower) const {
  const std::uint32_t begin = Acknowledged(follower);
  if (begin == LogSize()) return std::nullopt;
  // Group the entries by (map id, event), keeping log order within each group.
  std::vector<std::vector<VoxelIndex>> by_group;  // index 2 * map id + event
  for (std::size_t i = begin; i < log_.size(); ++i) {
    const MapVoxel& entry = log_[i];
    const std::size_t group = 2u * entry.map_id + static_cast<std::size_t>(entry.event);
    if (group >= by_group.size()) by_group.resize(group + 1u);
    by_group[group].push_back(entry.voxel);
  }
  MapUpdate update;
  update.begin_entry = begin;
  update.end_entry = LogSize();
  for (std::size_t group = 0; group < by_group.size(); ++group) {
    if (by_group[group].empty()) continue;
    update.sections.push_back(
        {static_cast<std::uint16_t>(group / 2), static_cast<VoxelEvent>(group % 2), std::move(by_group[group])});
  }
  return update;
}

void MapShareTracker::Acknowledge(std::string_view follower, std::uint32_t through_entry) {
  SI_CHECK(through_entry <= LogSize(), "acknowledgement beyond the log");
  auto it = acknowledged_.find(follower);
  if (it == acknowledged_.end()) it = acknowledged_.emplace(std::string(follower), 0).first;
  if (through_entry > it->second) it->second = through_entry;
}

void MapShareTracker::Forget(std::string_view follower) {
  const auto it = acknowledged_.find(follower);
  if (it != acknowledged_.end()) acknowledged_.erase(it);
}

}  // namespace si::map
