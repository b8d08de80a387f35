#include "caric/caric_vehicle_state.h"

#include <algorithm>

namespace si::caric {

using map::VoxelIndex;
using map::VoxelMap;

bool CaricVehicle::RequiresSeen(const VoxelMap& m) const {
  return config.fly_seen_free_only && (!IsExplorer() || Blind()) && maps && &m != &maps->global();
}

bool CaricVehicle::Blind() const {
  return IsExplorer() && config.fly_seen_free_only && now_s - last_scan_s > config.lidar_silent_after_s;
}

bool CaricVehicle::Passable(const VoxelMap& m, const VoxelIndex& v) const {
  return m.IsFree(v) && (!RequiresSeen(m) || m.IsSeen(v));
}

search::GridView CaricVehicle::View(const VoxelMap& m) const {
  const VoxelIndex max{m.dims().x - 1, m.dims().y - 1, m.dims().z - 1};
  if (RequiresSeen(m)) {
    return search::GridView{search::IndexBox{VoxelIndex{0, 0, 0}, max},
                            [&m](const VoxelIndex& v) { return m.IsOccupied(v) || !m.IsSeen(v); }};
  }
  return search::GridView{search::IndexBox{VoxelIndex{0, 0, 0}, max},
                          [&m](const VoxelIndex& v) { return m.IsOccupied(v); }};
}

std::vector<VoxelIndex> CaricVehicle::Obstacles(const VoxelMap& m, const std::vector<std::string>& ignore) const {
  std::vector<VoxelIndex> out;
  for (const auto& [other, o] : others) {
    if (now_s - o.heard_s > kCaricIntentValid_s) continue;
    if (std::find(ignore.begin(), ignore.end(), other) != ignore.end()) continue;
    out.push_back(m.IndexOf(o.position_m));
    if (o.has_intent) {
      out.push_back(m.IndexOf(o.current_m));
      out.push_back(m.IndexOf(o.next_m));
    }
  }
  return out;
}

std::vector<Vec3> CaricVehicle::OtherPositions() const {
  std::vector<Vec3> out;
  for (const auto& [other, o] : others) {
    if (now_s - o.heard_s > 5.0) continue;
    out.push_back(o.position_m);
  }
  return out;
}

bool CaricVehicle::SilentSince(const std::string& other, double since_s, double timeout_s) const {
  const auto it = others.find(other);
  const double heard_s = it == others.end() ? -1e18 : it->second.heard_s;
  return now_s - std::max({heard_s, since_s, assigned_s}) > timeout_s;
}

const HeardVehicle* CaricVehicle::Leader() const {
  if (!team) return nullptr;
  const auto it = others.find(team->team.leader);
  return it == others.end() ? nullptr : &it->second;
}

std::vector<std::string> CaricVehicle::Followers() const {
  std::vector<std::string> out;
  if (team) out = team->team.photographers;
  if (next_team) {
    for (const std::string& p : next_team->photographers) {
      if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
    }
  }
  return out;
}

}  // namespace si::caric
