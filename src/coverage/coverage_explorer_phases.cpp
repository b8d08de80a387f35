// The explorer's phase handlers: it climbs, maps its clusters (loops around each, the camera on the
// structure), plans views (early for its team, and a final plan), delivers each teammate its tour
// (flying to those out of sight), and tours, sharing what is left again among those in sight.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "coverage/coverage_phases.h"
#include "coverage/coverage_takeoff.h"
#include "coverage/coverage_views.h"
#include "coverage/frontier_probe.h"

namespace si::coverage {
namespace {

constexpr double kAdoptedMappingShare = 0.7;  // of the time limit: the deadline for adopted boxes

// The camera on the structure while mapping: the nearest cluster's centre at this height (null: none).
const BoxCluster* LookAtNearestCluster(CoverageVehicle& v) {
  const BoxCluster* nearest = nullptr;
  double best = 1e18;
  for (const BoxCluster& c : v.clusters) {
    const double d = (0.5 * (c.min_m + c.max_m) - v.position_m).head<2>().norm();
    if (d < best) {
      best = d;
      nearest = &c;
    }
  }
  if (nearest != nullptr) {
    const Vec3 centre = 0.5 * (nearest->min_m + nearest->max_m);
    v.look_at_m = Vec3(centre.x(), centre.y(), std::clamp(v.position_m.z(), nearest->min_m.z(), nearest->max_m.z()));
  }
  return nearest;
}

// On to kPlan: the final plan (`final_plan`) or an early one.
void StartPlan(CoverageVehicle& v, bool final_plan, sim::PlannerOutput& out) {
  v.final_plan = final_plan;
  v.last_view_plan_s = v.now_s;
  EnterPhase(v, CoveragePhase::kPlan);
  v.pilot.Hold(out);
}

// Whether a teammate in sight is out of views (or, with the explorer out of views itself, has some
// left): then what is left is shared again now.
bool TeammateWaitsForViews(const CoverageVehicle& v) {
  const CoverageTeamLedger& t = v.team;
  bool idle_member = false;
  for (const std::string& m : t.members) {
    const auto it = t.others.find(m);
    idle_member =
        idle_member || (it != t.others.end() && v.now_s - it->second.heard_s <= kHeardRecently_s &&
                        it->second.phase == static_cast<std::uint8_t>(CoveragePhase::kFollow) && t.tours.count(m) == 0);
  }
  // Out of views itself while a teammate in sight has some: share again now.
  bool member_busy = false;
  for (const std::string& m : t.members) {
    const auto it = t.others.find(m);
    member_busy = member_busy || (it != t.others.end() && v.now_s - it->second.heard_s <= kHeardRecently_s &&
                                  it->second.views_left >= kWorthSharing && t.tours.count(m) == 0);
  }
  return idle_member || (v.stop_i >= v.stops.size() && member_busy);
}

// Lost teammates' views taken over; now and then, and whenever a teammate in sight has run out of
// views, everything not yet done is shared again among those in sight (the lidar maps on meanwhile:
// new surface joins in).
void ShareAgainWhenDue(CoverageVehicle& v) {
  TakeOverLostTeammates(v);
  const bool idle_member = TeammateWaitsForViews(v);
  const bool due = v.config.plan_period_s > 0.0 && v.now_s - v.last_view_plan_s >= v.config.plan_period_s;
  if (v.config.replan_tours && (due || (idle_member && v.now_s - v.last_view_plan_s >= 5.0))) {
    v.last_view_plan_s = v.now_s;
    PlanViews(v, true, false);
  }
}

// Out of views: whether it probes the map's frontiers rather than go home or help another.
bool WillProbe(const CoverageVehicle& v) {
  return v.config.probe_frontiers && !v.probes_exhausted && v.final_planned && v.team.leader.empty() &&
         v.stop_i >= v.stops.size();
}

// The next frontier to probe, with the time its leg may take (twice the search's path at the mapping
// speed, and a view's bound); false when none within reach is worth it.
bool ChooseProbe(CoverageVehicle& v) {
  ProbeSearch search;
  search.max_voxels = static_cast<std::size_t>(v.config.probe_search_voxels);
  search.min_gain_voxels = v.config.probe_min_gain_voxels;
  search.visited_radius_m = v.config.probe_visited_radius_m;
  const std::optional<ProbeGoal> goal = NextProbeGoal(*v.map, v.position_m, v.probed_m, search);
  if (!goal) return false;
  v.probe_goal_m = goal->position_m;
  v.probe_leg_max_s = v.now_s + 2.0 * goal->path_m / v.config.mapping_speed_mps + v.config.give_up_stop_s;
  return true;
}

}  // namespace

void AddToRoute(CoverageVehicle& v, const std::vector<BoxCluster>& all) {
  std::vector<int> mine(all.size());
  for (std::size_t k = 0; k < mine.size(); ++k) mine[k] = static_cast<int>(k);
  // Nearest cluster first, then the nearest to the last.
  Vec3 from = v.route.empty() ? v.position_m : v.route.back();
  while (!mine.empty()) {
    std::size_t best = 0;
    double best_d = 1e18;
    for (std::size_t k = 0; k < mine.size(); ++k) {
      const BoxCluster& c = all[static_cast<std::size_t>(mine[k])];
      const double d = (0.5 * (c.min_m + c.max_m) - from).head<2>().norm();
      if (d < best_d) {
        best_d = d;
        best = k;
      }
    }
    const BoxCluster& c = all[static_cast<std::size_t>(mine[best])];
    v.clusters.push_back(c);
    const std::vector<Vec3> loop =
        OrbitRoute(c, v.config.orbit_distance_m, v.config.orbit_layer_spacing_m, v.config.min_altitude_m + 2.0, from);
    // OrbitRoute's layers are closed loops of nine points each.
    for (std::size_t k = 9; k <= loop.size(); k += 9) v.loop_ends.push_back(v.route.size() + k);
    v.route.insert(v.route.end(), loop.begin(), loop.end());
    if (!loop.empty()) from = loop.back();
    mine.erase(mine.begin() + static_cast<std::ptrdiff_t>(best));
  }
}

void ExplorerTakeoff(CoverageVehicle& v, const sim::Observation& /*obs*/, sim::PlannerOutput& out) {
  if (StepTakeoff(v, out)) EnterPhase(v, CoveragePhase::kMap);
}

void ExplorerMap(CoverageVehicle& v, const sim::Observation& obs, sim::PlannerOutput& out) {
  // A lost explorer's boxes, adopted, may be mapped later.
  const double share = v.team.adopted.empty() ? v.config.mapping_time_share
                                              : std::max(v.config.mapping_time_share, kAdoptedMappingShare);
  const bool out_of_time = obs.mission_time_s >= share * obs.time_limit_s;
  if (v.route_i >= v.route.size() || out_of_time) {
    StartPlan(v, true, out);
    return;
  }
  const std::size_t early = static_cast<std::size_t>(v.config.early_plan_after_loops);
  const bool loops_done = early > 0 && early <= v.loop_ends.size() && v.route_i >= v.loop_ends[early - 1];
  const bool early_time =
      v.config.early_plan_time_share > 0.0 && obs.mission_time_s >= v.config.early_plan_time_share * obs.time_limit_s;
  if (!v.early_planned && !v.team.members.empty() && early > 0 && (loops_done || early_time)) {
    v.early_planned = true;
    StartPlan(v, false, out);
    return;
  }
  if (v.early_planned && v.config.plan_period_s > 0.0 && v.now_s - v.last_view_plan_s >= v.config.plan_period_s) {
    v.last_view_plan_s = v.now_s;
    PlanViews(v, false, false);  // for the teammates in sight; their tours go out with the map while it maps on
  }
  const Vec3 goal = v.route[v.route_i];
  const BoxCluster* nearest = LookAtNearestCluster(v);
  if (v.pilot.FlyTo(goal, v.config.mapping_speed_mps, out, 2.0) || v.pilot.failed_plans() > 5) {
    ++v.route_i;
    v.pilot.ClearPath();
    v.pilot.ForgetFailedPlans();
  }
  if (nearest != nullptr && out.setpoint) v.pilot.Aim(v.look_at_m, out);
}

void ExplorerPlan(CoverageVehicle& v, const sim::Observation& /*obs*/, sim::PlannerOutput& out) {
  // Everyone shares the first plan and the first final one (delivered by flying to each); a final
  // plan after adopting a lost explorer's boxes, those in sight.
  PlanViews(v, v.final_plan, !v.final_plan || !v.final_planned);
  if (v.final_plan) v.final_planned = true;
  if (!v.team.tours.empty()) {
    EnterPhase(v, CoveragePhase::kDeliver);
  } else {
    EnterPhase(v, v.final_plan ? CoveragePhase::kTour : CoveragePhase::kMap);
  }
  v.pilot.Hold(out);
}

void ExplorerDeliver(CoverageVehicle& v, const sim::Observation& /*obs*/, sim::PlannerOutput& out) {
  CoverageTeamLedger& t = v.team;
  if (t.tours.empty() || v.now_s - v.phase_started_s > v.config.rendezvous_timeout_s) {
    if (v.final_plan) {
      while (!t.tours.empty()) GiveUpDelivery(v, t.tours.begin()->first);
    }
    // After an early plan: on with the mapping.
    EnterPhase(v, v.final_plan ? CoveragePhase::kTour : CoveragePhase::kMap);
    v.pilot.Hold(out);
    return;
  }
  const std::string& member = t.tours.begin()->first;
  const auto it = t.others.find(member);
  if (it != t.others.end() && v.now_s - it->second.heard_s <= kHeardRecently_s) {
    v.pilot.Hold(out);  // in sight: the tour and the map go out every period until acknowledged
    return;
  }
  const Vec3 toward = it != t.others.end() ? it->second.position_m : v.start_m;
  if (!v.pilot.FlyTo(toward + Vec3(0, 0, 10.0), v.config.transit_speed_mps, out, 2.0) && v.pilot.failed_plans() > 5) {
    if (v.final_plan) {
      GiveUpDelivery(v, member);  // unreachable: that teammate flies what it holds
    } else {
      t.tours.erase(t.tours.begin());
    }
    v.pilot.ForgetFailedPlans();
  }
}

void ExplorerTour(CoverageVehicle& v, const sim::Observation& obs, sim::PlannerOutput& out) {
  if (v.final_plan && v.team.leader.empty()) ShareAgainWhenDue(v);
  if (WillProbe(v)) {
    EnterPhase(v, CoveragePhase::kProbe);
    v.pilot.Hold(out);
    return;
  }
  StepTour(v, obs, out);
}

void ExplorerProbe(CoverageVehicle& v, const sim::Observation& /*obs*/, sim::PlannerOutput& out) {
  ShareAgainWhenDue(v);
  if (v.stop_i < v.stops.size() || (!v.probe_goal_m && !ChooseProbe(v))) {
    // Views again (its own share of a new plan), or no frontier left worth it: the tour goes on, or
    // ends as any tour does.
    if (v.stop_i >= v.stops.size()) v.probes_exhausted = true;
    EnterPhase(v, CoveragePhase::kTour);
    v.pilot.Hold(out);
    return;
  }
  const bool there = v.pilot.FlyTo(*v.probe_goal_m, v.config.mapping_speed_mps, out, 1.0);
  if (there || v.pilot.failed_plans() > 5 || v.now_s > v.probe_leg_max_s) {
    v.probed_m.push_back(*v.probe_goal_m);  // reached, or out of reach: not sought again
    v.probe_goal_m.reset();
    v.pilot.ClearPath();
    v.pilot.ForgetFailedPlans();
  }
  if (LookAtNearestCluster(v) != nullptr && out.setpoint) v.pilot.Aim(v.look_at_m, out);
}

}  // namespace si::coverage
