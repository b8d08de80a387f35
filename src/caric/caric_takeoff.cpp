#include "caric/caric_takeoff.h"

#include <algorithm>
#include <string>

#include "search/priority.h"

namespace si::caric {
namespace {

constexpr double kClimbReached_m = 0.5;  // the climb is done within this of its target

search::VehicleRank RankOf(const CaricVehicle& v, const std::string& name) {
  const auto r = v.roles.find(name);
  const bool photographer = r != v.roles.end() && r->second == sim::NodeRole::kPhotographer;
  return search::VehicleRank{photographer ? search::VehicleRole::kPhotographer : search::VehicleRole::kExplorer, name};
}

double Horizontal(const Vec3& a, const Vec3& b) { return (a - b).head<2>().norm(); }

// A photographer with a team stays down while its leader is within the follow distance of it.
bool LeaderNear(const CaricVehicle& v) {
  if (v.IsExplorer() || !v.team || v.phase != CaricPhase::kTransfer) return false;
  const HeardVehicle* leader = v.Leader();
  if (leader == nullptr || v.now_s - leader->heard_s > kCaricIntentValid_s) return false;
  const double follow_m =
      (v.config.follow_distance_voxels + static_cast<double>(v.member_index)) * v.config.map.voxel_size_m;
  return Horizontal(leader->position_m, v.position_m) < follow_m;
}

}  // namespace

const char* TakeoffBlocker(const CaricVehicle& v, double& climb_to_z_m) {
  climb_to_z_m = v.home_m.z();
  const bool bounded_out = v.now_s - v.takeoff.wait_began_s > v.config.takeoff_wait_max_s;
  if (v.now_s - v.takeoff.wait_began_s < v.config.takeoff_listen_s) return "listening";
  // A photographer without a team has nowhere to go: on the ground it is safe (and at home).
  if (!v.IsExplorer() && !v.team) return "no team";
  // Airborne vehicles at or below the climb height count within a voxel more than the clearance (they
  // may be flying past, as an explorer working a box beside the spawns); after the bound only those
  // whose body would touch ours on the way up, and the climb stops below them.
  const double near_m = v.config.takeoff_clearance_m + v.config.map.voxel_size_m;
  const char* blocker = nullptr;
  for (const auto& [other, o] : v.others) {
    if (v.now_s - o.heard_s > kCaricIntentValid_s) continue;
    const double h = Horizontal(o.position_m, v.start_m);
    const bool airborne = o.position_m.z() > v.start_m.z() + kTakeoffAirborne_m;
    if (airborne && o.position_m.z() < v.home_m.z() + v.config.takeoff_vertical_gap_m) {
      if (!bounded_out && h < near_m) return "airborne vehicle near";
      if (bounded_out && h < kTakeoffContact_m)
        climb_to_z_m = std::min(climb_to_z_m, o.position_m.z() - v.config.takeoff_vertical_gap_m);
    } else if (!airborne && !bounded_out && h < v.config.takeoff_clearance_m &&
               search::HasPriority(RankOf(v, other), RankOf(v, v.name))) {
      blocker = "after a higher-ranked neighbour";
    }
  }
  if (blocker != nullptr) return blocker;
  if (climb_to_z_m < v.start_m.z() + v.config.takeoff_vertical_gap_m) return "column occupied low";
  if (!bounded_out && LeaderNear(v)) return "leader near";
  return nullptr;
}

bool StepTakeoff(CaricVehicle& v, sim::PlannerOutput& out) {
  TakeoffState& t = v.takeoff;
  if (t.stage == TakeoffStage::kDone) return false;
  if (t.stage == TakeoffStage::kGround) {
    // Back home without ever lifting (no team, or the time ran out): it is home already.
    if (v.phase == CaricPhase::kReturnHome || v.phase == CaricPhase::kHome) {
      v.phase = CaricPhase::kHome;
      t.blocker = "home";
    } else {
      double climb_to_z_m = v.home_m.z();
      t.blocker = TakeoffBlocker(v, climb_to_z_m);
      if (t.blocker == nullptr) {
        t.stage = TakeoffStage::kClimb;
        t.climb_began_s = v.now_s;
        t.target_m = Vec3(v.start_m.x(), v.start_m.y(), climb_to_z_m);
      }
    }
    if (t.stage == TakeoffStage::kGround) {
      // Pressed onto the ground where it stands (the ground holds it at its resting height).
      const Vec3 ground = v.start_m - Vec3(0, 0, v.start_m.z() < 1.0 ? 0.2 : 0.0);
      out.setpoint = sim::Setpoint::HoldAt(ground, v.motion.hold_yaw_rad);
      return true;
    }
  }
  t.blocker = nullptr;
  if ((v.position_m - t.target_m).norm() < kClimbReached_m ||
      v.now_s - t.climb_began_s > v.config.takeoff_climb_max_s) {
    t.stage = TakeoffStage::kDone;
    v.motion.hold_m = v.position_m;
    v.motion.ClearPath();
    v.motion.last_plan_s = v.now_s - v.config.replan_period_s;
    return false;
  }
  out.setpoint = sim::Setpoint::HoldAt(t.target_m, v.motion.hold_yaw_rad);
  return true;
}

}  // namespace si::caric
