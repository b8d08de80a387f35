#include "coverage/coverage_takeoff.h"

#include <algorithm>
#include <cmath>

namespace si::coverage {
namespace {

constexpr double kClimbReached_m = 0.5;  // the climb is done within this of its target
constexpr double kMinClimb_m = 1.0;      // a column that allows less than this above the spawn is not climbed
// The slow climb through unseen space holds a point this far ahead at takeoff_slow_climb_mps (the
// position controller closes a 0.5 m gap at about that speed).
constexpr double kSlowClimbLookahead_s = 1.0;

double Horizontal(const Vec3& a, const Vec3& b) { return (a - b).head<2>().norm(); }

bool BoundedOut(const CoverageVehicle& v) { return v.now_s - v.phase_started_s > v.config.takeoff_wait_max_s; }

bool InTheAir(const CoverageVehicle& v, const HeardVehicle& o) {
  return o.position_m.z() > v.start_m.z() + kAirborneAboveSpawn_m;
}

// How high the column above the spawn may be climbed on the map: under the map's clearance below the
// first occupied voxel within a voxel of its axis (the ground it stands on, in the spawn's layer, does
// not count), and, near a box, up to the first voxel on its axis nobody has seen.
struct ColumnLimits {
  double occupied_z_m;
  double seen_free_z_m;
};

ColumnLimits ScanColumn(const CoverageVehicle& v, double top_z_m) {
  const map::VoxelMap& m = v.map->voxels();
  const double size = v.config.voxel_size_m;
  const double clearance = v.config.clearance_voxels * size;
  const VoxelIndex base = m.IndexOf(v.start_m);
  const int top = m.IndexOf(Vec3(v.start_m.x(), v.start_m.y(), top_z_m + clearance + size)).z;
  ColumnLimits c{top_z_m, top_z_m};
  for (int k = base.z + 1; k <= top; ++k) {
    const double bottom_z = m.CenterOf({base.x, base.y, k}).z() - 0.5 * size;
    const VoxelIndex axis{base.x, base.y, k};
    if (m.Contains(axis) && v.map->NearBox(axis) && !m.IsSeen(axis))
      c.seen_free_z_m = std::min(c.seen_free_z_m, bottom_z - 0.5 * size);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const VoxelIndex q{base.x + dx, base.y + dy, k};
        if (m.Contains(q) && m.IsOccupied(q)) {
          c.occupied_z_m = std::min(c.occupied_z_m, bottom_z - clearance);
          return c;
        }
      }
    }
  }
  return c;
}

// The highest the climb may go under the vehicles in the air within `near_m` of the column above it
// (takeoff_vertical_gap_m under each).
double UnderOthers(const CoverageVehicle& v, double top_z_m, double near_m) {
  for (const auto& [name, o] : v.team.others) {
    if (v.now_s - o.heard_s > kHeardRecently_s || !InTheAir(v, o)) continue;
    if (Horizontal(o.position_m, v.start_m) >= near_m || o.position_m.z() < v.position_m.z() - 0.3) continue;
    top_z_m = std::min(top_z_m, o.position_m.z() - v.config.takeoff_vertical_gap_m);
  }
  return top_z_m;
}

// Another vehicle in the air within the clearance of the column and within the vertical gap: the
// climbing vehicle stays in its column.
bool ColumnShared(const CoverageVehicle& v) {
  return std::any_of(v.team.others.begin(), v.team.others.end(), [&](const auto& entry) {
    const HeardVehicle& o = entry.second;
    return v.now_s - o.heard_s <= kHeardRecently_s && InTheAir(v, o) &&
           Horizontal(o.position_m, v.start_m) < v.config.takeoff_clearance_m &&
           std::abs(o.position_m.z() - v.position_m.z()) < v.config.takeoff_vertical_gap_m;
  });
}

// The neighbours' part of TakeoffBlocker.
const char* NeighbourBlocker(const CoverageVehicle& v, bool bounded_out, double& climb_to_z_m) {
  const char* blocker = nullptr;
  for (const auto& [name, o] : v.team.others) {
    if (v.now_s - o.heard_s > kHeardRecently_s) continue;
    const double h = Horizontal(o.position_m, v.start_m);
    if (InTheAir(v, o)) {
      if (o.position_m.z() >= v.home_m.z() + v.config.takeoff_vertical_gap_m) continue;
      if (!bounded_out && h < v.config.takeoff_clearance_m) return "vehicle in the air near";
      if (h < kBodiesTouch_m) climb_to_z_m = std::min(climb_to_z_m, o.position_m.z() - v.config.takeoff_vertical_gap_m);
      continue;
    }
    const auto index = v.team.roster_index_of.find(name);
    const auto phase = static_cast<CoveragePhase>(o.phase);
    const bool wants_to_lift = phase == CoveragePhase::kStart || phase == CoveragePhase::kTakeoff;
    if (!bounded_out && h < v.config.takeoff_clearance_m && wants_to_lift && index != v.team.roster_index_of.end() &&
        index->second < v.roster_index)
      blocker = "after an earlier neighbour";
  }
  return blocker;
}

}  // namespace

const char* TakeoffBlocker(const CoverageVehicle& v, double& climb_to_z_m) {
  climb_to_z_m = v.home_m.z();
  if (v.now_s - v.phase_started_s < v.config.takeoff_listen_s) return "listening";
  const bool bounded_out = BoundedOut(v);
  if (const char* b = NeighbourBlocker(v, bounded_out, climb_to_z_m)) return b;
  const ColumnLimits c = ScanColumn(v, climb_to_z_m);
  climb_to_z_m = std::min(climb_to_z_m, c.occupied_z_m);
  if (!bounded_out) climb_to_z_m = std::min(climb_to_z_m, c.seen_free_z_m);
  if (climb_to_z_m < v.start_m.z() + kMinClimb_m) return bounded_out ? "column occupied" : "column not seen free";
  return nullptr;
}

bool StepTakeoff(CoverageVehicle& v, sim::PlannerOutput& out) {
  if (!v.climbing) {
    double climb_to_z_m = v.home_m.z();
    v.takeoff_blocker = TakeoffBlocker(v, climb_to_z_m);
    if (v.takeoff_blocker != nullptr) {
      // Pressed onto the ground where it stands (the ground holds it at its resting height).
      const Vec3 ground = v.start_m - Vec3(0, 0, v.start_m.z() < 1.0 ? 0.2 : 0.0);
      out.setpoint = sim::Setpoint::HoldAt(ground, v.yaw_rad);
      return false;
    }
    v.climbing = true;
    v.climb_began_s = v.now_s;
  }
  v.takeoff_blocker = nullptr;
  const bool bounded_out = BoundedOut(v);
  const ColumnLimits c = ScanColumn(v, v.home_m.z());
  const double target_z =
      std::max(v.start_m.z(), UnderOthers(v, std::min(v.home_m.z(), c.occupied_z_m), v.config.takeoff_clearance_m));
  // Up to what was seen free; after the bound, on through unseen space, slowly.
  double goal_z = std::min(target_z, std::max(c.seen_free_z_m, v.position_m.z()));
  if (bounded_out && goal_z < target_z)
    goal_z = std::min(target_z, v.position_m.z() + v.config.takeoff_slow_climb_mps * kSlowClimbLookahead_s);
  const bool there = std::abs(v.position_m.z() - target_z) < kClimbReached_m && !ColumnShared(v);
  if (there || v.now_s - v.climb_began_s > v.config.takeoff_climb_max_s) {
    v.climbing = false;
    return true;
  }
  out.setpoint = sim::Setpoint::HoldAt(Vec3(v.start_m.x(), v.start_m.y(), goal_z), v.yaw_rad);
  return false;
}

}  // namespace si::coverage
