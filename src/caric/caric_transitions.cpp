#include "caric/caric_transitions.h"

#include <algorithm>
#include <memory>

#include "caric/caric_motion.h"
#include "search/layer_search.h"
#include "search/spiral.h"

namespace si::caric {
namespace {

using map::VoxelIndex;
using map::VoxelMap;

// Space kept around the boxes when the global map has to move to a site: the spawns, the GCS and the
// ways between them and the boxes lie within it on the CARIC sites and the generated ones.
constexpr double kSiteMargin_m = 100.0;

// A layer a vehicle can fly: some voxel centre a voxel above the ground voxels.
bool LayerFlyable(const map::Submap& sub, int layer, const CaricConfig& config) {
  for (const VoxelIndex& voxel : sub.VoxelsInLayer(layer)) {
    if (sub.map().CenterOf(voxel).z() >= config.map.ground_clearance_m + config.map.voxel_size_m) return true;
  }
  return false;
}

bool StepLayerTask(CaricVehicle& v, const sim::Observation& obs) {
  LayerTask& task = v.task;
  map::Submap& sub = v.maps->submap(task.map_id);
  VoxelMap& m = sub.map();
  const search::GridView view = v.View(m);
  while (task.layer_index < task.layers.size()) {
    const int layer = task.layers[task.layer_index];
    VoxelIndex voxel = m.IndexOf(v.position_m);
    if (!v.motion.path_voxels.empty() && v.motion.path_map == task.map_id) voxel = v.motion.path_voxels.back();
    const std::vector<VoxelIndex> obstacles = v.Obstacles(m);
    if (!m.Contains(voxel) || voxel.z != layer || !v.Passable(m, voxel)) {
      // Get into the layer first: the free voxels of the layer ring by ring around our x, y.
      if (task.enter_attempts >= 3) {
        ++task.layer_index;
        task.enter_attempts = 0;
        continue;
      }
      ++task.enter_attempts;
      const int cx = std::clamp(voxel.x, 0, m.dims().x - 1);
      const int cy = std::clamp(voxel.y, 0, m.dims().y - 1);
      const std::vector<VoxelIndex> ring = search::RingOrder(view.bounds, layer, cx, cy, -1);
      int tries = 0;
      for (const VoxelIndex& c : ring) {
        if (!v.Passable(m, c)) continue;
        if (std::find(obstacles.begin(), obstacles.end(), c) != obstacles.end()) continue;
        if (++tries > 12) break;
        if (PlanTo(v, m.CenterOf(c), task.map_id, v.config.transfer_max_expansions, {})) return true;
      }
      continue;  // counted: the loop tries this layer again at once, and skips it after three rounds
    }
    task.enter_attempts = 0;
    const bool fresh = !m.IsVisited(voxel);
    m.MarkVisited(voxel);
    if (task.aim && fresh) {
      StartAiming(v, m, voxel, obs.time_s);
      if (!v.motion.aim_targets.empty()) return true;
    }
    const bool seen_only = v.RequiresSeen(m);
    const auto interesting = [&m, seen_only](const VoxelIndex& u) {
      return m.IsInteresting(u) && !m.IsVisited(u) && (!seen_only || m.IsSeen(u));
    };
    search::LayerSearchResult r =
        search::NearestInLayer(view, voxel, layer, interesting, obstacles, v.config.layer_search);
    if (r.status != search::LayerSearchStatus::kFound && task.boundary_when_empty) {
      bool any_occupied = false;
      for (const VoxelIndex& u : sub.VoxelsInLayer(layer)) {
        if (m.IsOccupied(u) && m.CenterOf(u).z() >= v.config.map.ground_clearance_m) {
          any_occupied = true;
          break;
        }
      }
      if (!any_occupied) {
        const auto unvisited = [&m, seen_only](const VoxelIndex& u) {
          return !m.IsVisited(u) && (!seen_only || m.IsSeen(u));
        };
        r = search::NearestOnLayerBoundary(view, voxel, layer, unvisited, obstacles, v.config.layer_search);
      }
    }
    if (r.status == search::LayerSearchStatus::kFound && r.path.size() >= 2) {
      SetPath(v, m, r.path);
      v.motion.path_map = task.map_id;
      v.motion.mark_path_visited = !task.aim;
      v.motion.last_plan_s = v.now_s;
      return true;
    }
    ++task.layer_index;
  }
  return false;
}

}  // namespace

// One layer in every `stride` of [begin, end), starting at the first flyable one.
std::vector<int> StrideLayers(const map::Submap& sub, int begin, int end, int stride, const CaricConfig& config) {
  while (begin < end && !LayerFlyable(sub, begin, config)) ++begin;
  std::vector<int> layers;
  for (int l = begin; l < end; l += stride) layers.push_back(l);
  return layers;
}

namespace {

// An explorer's team in a newer revision: members heard late join at once while it is still on its
// way to a box (nothing is split among the members yet), else at its next box (StartTransfer).
void OnRevision(CaricVehicle& v, const TaskAssignment& assignment) {
  if (!v.IsExplorer()) return;
  for (const TaskArea& t : assignment.areas) {
    if (t.team.leader != v.name || t.team.photographers == v.team->team.photographers) continue;
    if (v.phase == CaricPhase::kTransfer && !v.moving_on) {
      v.team->team = t.team;
      v.next_team.reset();
    } else {
      v.next_team = t.team;
    }
  }
}

}  // namespace

void OnAssignment(CaricVehicle& v, const TaskAssignment& assignment, const sim::Observation& obs) {
  if (v.team) {
    OnRevision(v, assignment);
    return;
  }
  for (const TaskArea& t : assignment.areas) {
    if (t.team.leader == v.name) v.team = t;
    for (std::size_t i = 0; i < t.team.photographers.size(); ++i) {
      if (t.team.photographers[i] == v.name) {
        v.team = t;
        v.member_index = i;
      }
    }
  }
  if (!v.team) {
    // Not named (not heard by the GCS in time): a revision that names it may come (gcs_planner.h).
    // A photographer waits for it on the ground for good (it cannot map for itself); an explorer waits
    // assignment_wait_max_s (CaricVehiclePlanner::Tick), then flies home.
    if (v.unnamed_since_s < 0) v.unnamed_since_s = obs.time_s;
    return;
  }
  v.assigned_s = obs.time_s;
  // The reference's global map is fixed around the origin; a site elsewhere, or larger, gets the same
  // map moved (and grown) over its boxes, the same for every vehicle, since all know the same boxes.
  Aabb site;
  for (const OrientedBox& box : *obs.boxes) {
    for (const Vec3& corner : box.Corners()) site.Extend(corner);
  }
  v.maps = std::make_unique<map::MapSet>(map::FitGlobalMap(v.config.map, site, kSiteMargin_m));
  for (const TaskBox& b : v.team->boxes) {
    // The axis flown is the one the GCS sent: a split part's longest side may be another.
    const int axis = static_cast<int>(b.axis);
    const bool reversed = (b.entry_m - b.box.center_m).dot(b.box.R_world_box.col(axis)) > 0.0;
    v.maps->AddSubmap(b.box, axis, reversed);
  }
  if (v.team->boxes.empty()) {
    StartReturnHome(v);
    return;
  }
  StartTransfer(v, 0, obs);
}

void StartTransfer(CaricVehicle& v, std::size_t box, const sim::Observation& obs) {
  if (v.next_team && v.team) {
    v.team->team = *v.next_team;  // the members heard late join from this box on
    v.next_team.reset();
  }
  v.transfer_best_m = 1e18;
  v.transfer_progress_s = obs.time_s;
  v.transfer_stalls = 0;
  v.moving_on = false;
  v.box = box;
  v.phase = CaricPhase::kTransfer;
  v.phase_since_s = obs.time_s;
  v.has_entry = false;
  v.region = 0;
  v.motion.ClearPath();
}

void StartReturnHome(CaricVehicle& v) {
  // Vehicles that started close together would hover close together: stack their homes, one voxel
  // per vehicle that comes earlier in the roster and started within a voxel (horizontally).
  int below = 0;
  for (const auto& [other, start] : v.starts) {
    const auto rank = [&](const std::string& n) {
      for (std::size_t i = 0; i < v.roster.size(); ++i) {
        if (v.roster[i] == n) return i;
      }
      return v.roster.size();
    };
    if (rank(other) < rank(v.name) && (start - v.start_m).head<2>().norm() < v.config.map.voxel_size_m) ++below;
  }
  v.home_m = v.start_m + Vec3(0, 0, v.config.home_height_m + v.config.map.voxel_size_m * below);
  v.moving_on = false;
  v.phase = CaricPhase::kReturnHome;
  v.phase_since_s = v.now_s;
  v.home_attempts = 0;
  v.motion.ClearPath();
}

std::vector<map::LayerRange> TeamRegions(const CaricVehicle& v, std::uint16_t map_id) {
  const map::Submap& sub = v.maps->submap(map_id);
  const int photographers = static_cast<int>(v.team->team.photographers.size());
  if (v.config.region_split == RegionSplit::kEqual)
    return sub.Regions(1 + photographers, v.config.explorer_region_weight);
  // Photographer k starts once the explorer has mapped k + 1 bottom layers; the explorer after all of
  // them (or at once when alone). Only the box geometry goes in, so every member computes the same.
  std::vector<int> delays;
  for (int k = 0; k < photographers; ++k) delays.push_back(k + 1);
  delays.push_back(photographers);
  int first = 0;
  while (first < sub.LayerCount() && !LayerFlyable(sub, first, v.config)) ++first;
  return map::SplitLayersByStartDelay(sub.LayerCount(), first, v.config.layer_stride, delays);
}

void StartInspecting(CaricVehicle& v, std::uint16_t map_id, const map::LayerRange& region) {
  v.task = LayerTask{};
  v.task.map_id = map_id;
  v.task.layers = StrideLayers(v.maps->submap(map_id), region.begin, region.end, v.config.layer_stride, v.config);
  v.task.aim = true;
  v.phase = CaricPhase::kInspect;
  v.phase_since_s = v.now_s;
}

void StartRegionWork(CaricVehicle& v, const sim::Observation& obs) {
  const std::uint16_t id = v.BoxMap();
  const map::Submap& sub = v.maps->submap(id);
  const std::size_t team_size = 1 + v.team->team.photographers.size();
  const std::vector<map::LayerRange> regions = TeamRegions(v, id);
  v.phase_since_s = obs.time_s;
  v.task = LayerTask{};
  v.task.map_id = id;
  // A lost photographer's region is not handed out: the explorer inspects it after its own.
  while (v.IsExplorer() && v.region + 1 < team_size && v.ledger.Lost(v.team->team.photographers[v.region])) {
    v.ledger.MarkTakenOver(v.team->team.photographers[v.region], v.box);
    v.ledger.QueueRegion(regions[v.region]);
    ++v.region;
  }
  if (v.IsExplorer() && v.region + 1 < team_size) {
    v.phase = CaricPhase::kExploreRegion;
    const map::LayerRange r = regions[v.region];
    const std::vector<int> layers = StrideLayers(sub, r.begin, r.end, r.size() + 1, v.config);
    if (!layers.empty()) v.task.layers = {layers.front()};
    v.task.aim = false;
    v.task.boundary_when_empty = true;
    return;
  }
  StartInspecting(v, id, v.IsExplorer() ? regions.back() : regions[v.member_index]);
}

VoxelIndex EntryColumnTarget(const CaricVehicle& v, std::uint16_t map_id, const Vec3& position) {
  const VoxelMap& m = v.maps->map(map_id);
  const VoxelIndex entry = m.IndexOf(v.entry_m);
  const VoxelIndex me = m.IndexOf(position);
  const int from_z = std::clamp(me.z, 0, m.dims().z - 1);
  const std::optional<VoxelIndex> voxel =
      search::NearestFreeInColumn(v.View(m), entry.x, entry.y, from_z, v.Obstacles(m));
  return voxel ? *voxel : entry;
}

bool AdvanceLayerTask(CaricVehicle& v, const PhaseTick& tick) {
  if (!tick.idle) return false;
  if (StepLayerTask(v, tick.obs)) return false;
  return v.motion.Idle();
}

void WaitForTeam(CaricVehicle& v, const sim::Observation& obs) {
  v.phase = CaricPhase::kWaitTeam;
  v.phase_since_s = obs.time_s;
  v.wait_began_s = obs.time_s;
  if (!v.IsExplorer()) v.last_done_sent_s = -1e9;
  const VoxelIndex target = EntryColumnTarget(v, v.BoxMap(), v.position_m);
  PlanTo(v, v.maps->map(v.BoxMap()).CenterOf(target), v.BoxMap(), v.config.transfer_max_expansions, {});
}

void StepReturnHome(CaricVehicle& v, const PhaseTick& tick, sim::PlannerOutput& /*out*/) {
  if (!tick.idle) return;
  if ((v.position_m - v.home_m).norm() < kCaricArrive_m * 2.0) {
    v.phase = CaricPhase::kHome;
    return;
  }
  if (v.now_s - v.motion.last_plan_s < 1.0) return;
  const double raise = v.IsExplorer() ? v.config.explorer_home_raise_m : v.config.photographer_home_raise_m;
  const Vec3 target = v.home_m + Vec3(0, 0, raise * v.home_attempts);
  // A vehicle that may fly only seen-free voxels in its box leaves the box through those (PlanTo's
  // guard): towers 2E2P's changi left box 2 at 51 m through voxels no lidar had seen and hit a tower.
  // With no such way out, it first goes back to the box's entry, where it came in.
  const bool in_box = v.team && v.maps && v.box + 1 < v.maps->MapCount() &&
                      v.maps->map(v.BoxMap()).Contains(v.maps->map(v.BoxMap()).IndexOf(v.position_m));
  const bool at_entry = v.has_entry && (v.position_m - v.entry_m).norm() < v.config.map.voxel_size_m;
  const std::uint16_t from_map = in_box && !at_entry ? v.BoxMap() : map::kGlobalMapId;
  if (PlanTo(v, target, from_map, v.config.return_home_max_expansions, {})) {
    v.motion.path.back() = target;
  } else if (from_map != map::kGlobalMapId && v.has_entry &&
             PlanTo(v, v.entry_m, v.BoxMap(), v.config.transfer_max_expansions, {})) {
    // To the entry first; from there home on the global map.
  } else if (v.home_attempts < 5) {
    ++v.home_attempts;
  } else {
    v.home_attempts = 0;  // no path on the map yet: keep trying (never fly blind)
  }
}

}  // namespace si::caric
