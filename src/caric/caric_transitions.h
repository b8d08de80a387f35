#pragma once
// How a `caric` UAV enters the phases more than one handler leads to, and the work both roles share
// (docs/caric-rules.md §16.3-§16.7): the assignment, transfer to a box, the team's layer regions,
// inspecting a region layer by layer, waiting for the team in the entry column, and the way home.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "caric/caric_vehicle_state.h"
#include "caric/task_area.h"
#include "sim/planner.h"

namespace si::caric {

// What a phase handler gets each tick besides the vehicle.
struct PhaseTick {
  const sim::Observation& obs;
  bool idle = false;  // no path and nothing to aim at when this tick's decision began
};

// One layer in every `stride` of [begin, end) of `sub`, starting at the first a vehicle can fly.
std::vector<int> StrideLayers(const map::Submap& sub, int begin, int end, int stride, const CaricConfig& config);

// The GCS's assignment (the first one only): the team, one submap per box, then transfer to the first
// box (or home, with no team or no box).
void OnAssignment(CaricVehicle& v, const TaskAssignment& assignment, const sim::Observation& obs);
void StartTransfer(CaricVehicle& v, std::size_t box, const sim::Observation& obs);
// Home is the start, home_height_m up, stacked a voxel per vehicle earlier in the roster that started
// within a voxel.
void StartReturnHome(CaricVehicle& v);

// The layer regions of the team in submap `map_id` (photographers first, the explorer last); every
// member computes the same from the box geometry.
std::vector<map::LayerRange> TeamRegions(const CaricVehicle& v, std::uint16_t map_id);
// kInspect over `region` of submap `map_id`, one layer in every stride, aiming at each visited voxel.
void StartInspecting(CaricVehicle& v, std::uint16_t map_id, const map::LayerRange& region);
// At the box's entry: an explorer explores the next photographer's region (lost photographers' regions
// go to its ledger), or inspects its own; a photographer inspects its region.
void StartRegionWork(CaricVehicle& v, const sim::Observation& obs);
// The free voxel of the entry column of submap `map_id` nearest to `position`'s height.
map::VoxelIndex EntryColumnTarget(const CaricVehicle& v, std::uint16_t map_id, const Vec3& position);

// Steps the layer task when idle (plans the next path or aim); true once the task is finished and the
// vehicle is idle.
bool AdvanceLayerTask(CaricVehicle& v, const PhaseTick& tick);
// kWaitTeam, from the entry column of the current box.
void WaitForTeam(CaricVehicle& v, const sim::Observation& obs);
// kReturnHome's handler, both roles: plan home (raised a little more after each failed plan).
void StepReturnHome(CaricVehicle& v, const PhaseTick& tick, sim::PlannerOutput& out);

}  // namespace si::caric
