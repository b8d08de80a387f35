// The phase handlers both roles share: the climb of the take-off, following an explorer, the tour
// (each view flown to, aimed at, held still for a capture), the upload visits it breaks off for, the
// way home and idling there.
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "coverage/coverage_phases.h"

namespace si::coverage {
namespace {

constexpr double kBlurFreeSpeedPerDepth = 0.272;  // 1/s: docs/caric-rules.md §8.7
// A view the pilot found no way to this many times in a row after its relaxed searches began
// (far_descent_failed_plans) is dropped at once (its voxel not flyable on this vehicle's map, or cut
// off), not held for until give_up_stop_s.
constexpr int kViewFailedRelaxedPlans = 2;
constexpr double kHomeProgress_m = 1.0;  // what counts as progress on the way home

// On a tour that has not heard the GCS for upload_period_s: the nearest place it has heard it from, if
// near enough (then it enters kUpload and holds; true).
bool StartUploadVisit(CoverageVehicle& v, sim::PlannerOutput& out) {
  if (!(v.config.upload_period_s > 0.0 && !v.gcs_heard_points.empty() &&
        v.now_s - v.gcs_heard_s > v.config.upload_period_s && v.now_s - v.phase_started_s > v.config.upload_period_s))
    return false;
  // The nearest place it has heard the GCS from.
  const Vec3 nearest =
      *std::min_element(v.gcs_heard_points.begin(), v.gcs_heard_points.end(), [&](const Vec3& a, const Vec3& b) {
        return (a - v.position_m).squaredNorm() < (b - v.position_m).squaredNorm();
      });
  if (!((nearest - v.position_m).norm() <= v.config.upload_visit_max_m)) return false;
  v.upload_goal_m = nearest;
  EnterPhase(v, CoveragePhase::kUpload);
  v.pilot.Hold(out);
  return true;
}

// Back on the tour from idling or the way home, with views handed out since and time for them.
bool BackToTour(CoverageVehicle& v, const sim::Observation& obs, sim::PlannerOutput& out) {
  if (!(v.stop_i < v.stops.size() && !v.out_of_time && !v.TimeToGoHome(obs))) return false;
  EnterPhase(v, CoveragePhase::kTour);
  v.pilot.Hold(out);
  return true;
}

// Where its team's work is: where its explorer's mapping loop around the nearest of its clusters
// starts (out of the boxes' margin, so flyable on any map; its explorer passes there).
std::optional<Vec3> TeamWorkPoint(const CoverageVehicle& v) {
  const CoverageTeamLedger& t = v.team;
  const auto e = std::find(t.explorers.begin(), t.explorers.end(), t.leader);
  if (e == t.explorers.end() || static_cast<std::size_t>(e - t.explorers.begin()) >= t.shares.size()) return {};
  const std::vector<BoxCluster>& share = t.shares[static_cast<std::size_t>(e - t.explorers.begin())];
  const auto nearest = std::min_element(share.begin(), share.end(), [&](const BoxCluster& a, const BoxCluster& b) {
    return (0.5 * (a.min_m + a.max_m) - v.position_m).squaredNorm() <
           (0.5 * (b.min_m + b.max_m) - v.position_m).squaredNorm();
  });
  if (nearest == share.end()) return {};
  const std::vector<Vec3> loop = OrbitRoute(*nearest, v.config.orbit_distance_m, v.config.orbit_layer_spacing_m,
                                            v.config.min_altitude_m + 2.0, v.position_m);
  if (loop.empty()) return {};
  return loop.front();
}

// Its explorer never heard: toward its team's boxes, where it would be heard (its explorer maps there).
// Silent for three times follow_silent_max_s (and no other explorer to join as lost): home, the way it
// came, rather than across space nobody mapped (true: it flew this tick).
bool FollowSilentLeader(CoverageVehicle& v, sim::PlannerOutput& out) {
  const auto leader = v.team.others.find(v.team.leader);
  const bool never_heard = leader == v.team.others.end();
  const double silent_s =
      v.now_s - (never_heard ? v.phase_started_s : std::max(leader->second.heard_s, v.phase_started_s));
  if (silent_s > 3.0 * v.config.follow_silent_max_s) {
    EnterPhase(v, CoveragePhase::kHome);
    v.pilot.Hold(out);
    return true;
  }
  if (!never_heard) return false;  // to where it was last heard
  const std::optional<Vec3> work = TeamWorkPoint(v);
  if (!work) return false;
  if (v.pilot.FlyTo(*work, v.config.transit_speed_mps, out, 2.0) || v.pilot.failed_plans() > 5) v.pilot.Hold(out);
  return true;
}

}  // namespace

void StepIdle(CoverageVehicle& v, const sim::Observation& obs, sim::PlannerOutput& out) {
  if (BackToTour(v, obs, out)) return;  // views handed out since
  if (v.position_m.z() > 0.5) {
    // A fixed point: holding wherever it is each tick would let it drift.
    out.setpoint = sim::Setpoint::HoldAt(v.idle_at_m.value_or(v.home_m), v.yaw_rad);
  }
}

void StepFollow(CoverageVehicle& v, const sim::Observation& /*obs*/, sim::PlannerOutput& out) {
  const CoverageTeamLedger& t = v.team;
  if (v.have_tour && v.map_acknowledged >= v.first_map_entries && v.stop_i < v.stops.size()) {
    EnterPhase(v, CoveragePhase::kTour);
    v.pilot.Hold(out);
    return;
  }
  const auto leader = t.others.find(t.leader);
  const bool leader_heard = leader != t.others.end() && v.now_s - leader->second.heard_s <= kHeardRecently_s;
  if (v.have_tour && leader_heard && !t.LeaderHasWork(v.now_s, kHeardRecently_s)) {
    EnterPhase(v, CoveragePhase::kHome);  // its explorer neither maps nor has views left to share
    v.pilot.Hold(out);
    return;
  }
  if (leader == t.others.end() || v.now_s - leader->second.heard_s > 10.0) {
    if (FollowSilentLeader(v, out)) return;
    // Where it was last seen near (or, for an explorer just joined, where it was last heard).
    if (v.follow_goal_m.x() > 1e17 && leader != t.others.end()) v.follow_goal_m = leader->second.position_m;
    if (v.follow_goal_m.x() < 1e17) {
      v.pilot.FlyTo(v.follow_goal_m, v.config.transit_speed_mps, out, 1.0);  // where it was last seen near
    } else {
      v.pilot.Hold(out);
    }
    return;
  }
  // A point follow_distance_m from the explorer on this side, moved only when the explorer has moved
  // well away from it (each move is a new search).
  const Vec3 e = leader->second.position_m;
  Vec3 away = v.position_m - e;
  if (away.norm() < 1e-6) away = Vec3::UnitX();
  const Vec3 goal = e + away.normalized() * v.config.follow_distance_m;
  if ((goal - v.follow_goal_m).norm() > 0.5 * v.config.follow_distance_m) v.follow_goal_m = goal;
  v.pilot.FlyTo(v.follow_goal_m, std::max(v.config.transit_speed_mps, v.config.mapping_speed_mps), out,
                2.0);  // it maps at that speed
}

void StepTour(CoverageVehicle& v, const sim::Observation& obs, sim::PlannerOutput& out) {
  if (v.stop_i >= v.stops.size()) {
    // Out of views while its explorer still maps or has views left: back with it for the next plan.
    EnterPhase(v, !v.team.leader.empty() && v.team.LeaderHasWork(v.now_s, 30.0) ? CoveragePhase::kFollow
                                                                                : CoveragePhase::kHome);
    v.pilot.Hold(out);
    return;
  }
  if (StartUploadVisit(v, out)) return;
  const msg::Stop& stop = v.stops[v.stop_i];
  v.tour_time_s += v.now_s - v.last_tick_s;
  const auto next = [&] {
    ++v.tour_views;
    ++v.stop_i;
    v.stop_started_s = v.now_s;
    v.dwell_since_s.reset();
    v.pilot.ClearPath();
    v.pilot.ForgetFailedPlans();
  };
  if (v.now_s - v.stop_started_s > v.config.give_up_stop_s ||
      v.pilot.failed_plans() >= v.config.far_descent_failed_plans + kViewFailedRelaxedPlans) {
    next();
    v.pilot.Hold(out);
    return;
  }
  const bool there = v.pilot.FlyTo(stop.position_m, v.config.transit_speed_mps, out);
  if ((stop.position_m - v.position_m).norm() < 6.0) v.pilot.Aim(stop.target_m, out);
  // Slow enough for a sharp capture at the stand-off (q_blur = 1 up to 0.272 d per second, with a
  // margin), and one capture period held: captures are automatic.
  const double settle_mps =
      std::min(v.config.settle_speed_mps, 0.9 * kBlurFreeSpeedPerDepth * v.config.standoff_share * v.d1_m);
  if (there && v.velocity_mps.norm() < settle_mps && v.pilot.Aimed(stop.target_m, obs)) {
    if (!v.dwell_since_s) v.dwell_since_s = v.now_s;
    if (v.now_s - *v.dwell_since_s >= v.config.dwell_s) next();
  }
}

void StepUpload(CoverageVehicle& v, const sim::Observation& /*obs*/, sim::PlannerOutput& out) {
  // Back on the tour once the GCS is heard again (uploaded), or at the spot without it.
  const bool heard = v.now_s - v.gcs_heard_s < 1.5;
  if (heard || v.pilot.FlyTo(v.upload_goal_m, v.config.transit_speed_mps, out, 1.0) ||
      v.now_s - v.phase_started_s > v.config.give_up_stop_s) {
    EnterPhase(v, CoveragePhase::kTour);
    v.pilot.Hold(out);
  }
}

void StepHome(CoverageVehicle& v, const sim::Observation& obs, sim::PlannerOutput& out) {
  if (BackToTour(v, obs, out)) return;
  // Progress watched: the way home must bring the vehicle kHomeProgress_m nearer every
  // home_stall_s (a home it cannot reach, a path found and lost each tick).
  const double to_home_m = (v.home_m - v.position_m).norm();
  if (v.now_s == v.phase_started_s || to_home_m < v.home_nearest_m - kHomeProgress_m) {
    v.home_nearest_m = to_home_m;
    v.home_progress_s = v.now_s;
  }
  if (v.pilot.FlyTo(v.home_m, v.config.transit_speed_mps, out)) {
    EnterPhase(v, CoveragePhase::kIdle);
  } else if (v.now_s - v.phase_started_s > v.config.home_max_s || v.now_s - v.home_progress_s > v.config.home_stall_s) {
    v.idle_at_m = v.position_m;  // home out of reach: it idles where it is, clear of everything it knows
    EnterPhase(v, CoveragePhase::kIdle);
    v.pilot.Hold(out);
  }
}

}  // namespace si::coverage
