#pragma once
// An explorer's view planning over its map (view_planning.h does the geometry): the views of the
// surface mapped since its last plan, shared out as tours among those who share the plan (tour_split.h),
// and what becomes of a tour it could not deliver.

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/math.h"
#include "coverage/coverage_map.h"
#include "coverage/coverage_messages.h"

namespace si::coverage {

struct CoverageVehicle;

// The views an explorer has planned so far.
struct PlannedViews {
  std::uint32_t plans = 0;
  std::vector<VoxelIndex> covered;             // surface voxels earlier plans' views cover (sorted)
  std::vector<std::pair<Vec3, Vec3>> planned;  // every view planned so far: position, aim point
  struct Reserved {
    msg::Stop stop;
    int gain = 0;  // surface voxels it sees that no other planned view does
  };
  std::vector<Reserved> reserve;  // views of little new surface, best first, until there is time for them
};

// The views of the surface mapped so far that no earlier plan covers (set cover); marks them covered.
[[nodiscard]] std::vector<msg::Stop> NewViews(CoverageVehicle& v);
// New views of the surface mapped so far, with (re-planning) the views not yet done of those who share
// the plan, shared among them: the explorer too once it has stopped mapping (`with_self`), and every
// teammate (`everyone`, delivered by flying to it) or only those in sight.
void PlanViews(CoverageVehicle& v, bool with_self, bool everyone);
// How many of the views handed to a teammate it has done, as last heard.
[[nodiscard]] std::size_t ViewsDone(const CoverageVehicle& v, const std::string& member);
// A tour that could not be delivered: the explorer flies its new views itself (after the final plan).
void GiveUpDelivery(CoverageVehicle& v, const std::string& member);

}  // namespace si::coverage
