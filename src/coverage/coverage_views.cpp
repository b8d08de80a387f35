#include "coverage/coverage_views.h"

#include <algorithm>

#include "coverage/coverage_vehicle_state.h"
#include "coverage/tour_split.h"
#include "coverage/tour_update.h"
#include "coverage/view_planning.h"

namespace si::coverage {
namespace {

constexpr double kDefaultViewTime_s = 4.0;  // a view's share of a tour, until one's own pace is known
constexpr double kHomeAllowance_s = 60.0;   // ... and the way home, when planning reserve views

// The teammates who share a plan: all (`everyone`) or those in sight.
std::vector<std::string> Sharers(const CoverageVehicle& v, bool everyone) {
  std::vector<std::string> sharing;
  for (const std::string& m : v.team.members) {
    const auto it = v.team.others.find(m);
    const bool in_sight = it != v.team.others.end() && v.now_s - it->second.heard_s <= kHeardRecently_s;
    // A teammate whose last tour is not yet acknowledged may or may not fly it: what it holds is not
    // known, so it keeps that tour.
    if (v.config.replan_tours && v.team.tours.count(m) != 0) continue;
    if (everyone || in_sight) sharing.push_back(m);
  }
  return sharing;
}

// Re-planning: the views not yet done of those sharing the plan join `pool`.
void AddViewsLeft(const CoverageVehicle& v, bool with_self, const std::vector<std::string>& sharing,
                  std::vector<msg::Stop>& pool) {
  if (with_self)
    pool.insert(pool.end(), v.stops.begin() + static_cast<std::ptrdiff_t>(std::min(v.stop_i, v.stops.size())),
                v.stops.end());
  for (const std::string& m : sharing) {
    const auto given = v.team.given.find(m);
    if (given == v.team.given.end()) continue;
    pool.insert(pool.end(), given->second.begin() + static_cast<std::ptrdiff_t>(ViewsDone(v, m)), given->second.end());
  }
}

// Reserve views join `pool` while it leaves those sharing it time: each view at the explorer's own
// pace so far (kDefaultViewTime_s until it has one), before the way home.
void AddReserveViews(CoverageVehicle& v, bool with_self, const std::vector<std::string>& sharing,
                     std::vector<msg::Stop>& pool) {
  if (!(v.time_limit_s > 0.0 && !v.views.reserve.empty())) return;
  const double sharers = static_cast<double>(sharing.size() + (with_self ? 1 : 0));
  const double pace_s = v.tour_views >= 10 ? v.tour_time_s / static_cast<double>(v.tour_views) : kDefaultViewTime_s;
  const double left_s = v.time_limit_s - v.mission_time_s - v.config.home_margin_s -
                        v.config.home_margin_share * v.time_limit_s - kHomeAllowance_s;
  while (!v.views.reserve.empty() && static_cast<double>(pool.size() + 1) * pace_s <= sharers * left_s) {
    pool.push_back(v.views.reserve.front().stop);
    v.views.reserve.erase(v.views.reserve.begin());
  }
}

// `pool` cut into one tour per sharer (the explorer first, `with_self`): its own joins its stops, the
// others' become the tours to deliver.
void HandOut(CoverageVehicle& v, bool with_self, const std::vector<std::string>& sharing,
             const std::vector<msg::Stop>& pool) {
  std::vector<Vec3> starts;
  if (with_self) starts.push_back(v.position_m);
  for (const std::string& m : sharing) {
    const auto it = v.team.others.find(m);
    starts.push_back(it != v.team.others.end() ? it->second.position_m : v.position_m);
  }
  if (starts.empty()) return;
  std::vector<Vec3> stop_positions;
  for (const msg::Stop& s : pool) stop_positions.push_back(s.position_m);
  const TourCost cost{v.config.transit_speed_mps, 3.0};
  const Vec3 from = with_self ? v.position_m : starts.front();
  const std::vector<std::vector<int>> pieces = SplitTour(from, stop_positions, static_cast<int>(starts.size()), cost);
  const std::vector<int> assignment = AssignPieces(starts, stop_positions, pieces, cost);
  const auto stops_of = [&](std::size_t member) {
    std::vector<msg::Stop> s;
    for (const int i : pieces[static_cast<std::size_t>(assignment[member])])
      s.push_back(pool[static_cast<std::size_t>(i)]);
    return s;
  };
  const std::size_t first_member = with_self ? 1 : 0;
  if (with_self) {
    const std::vector<msg::Stop> own = stops_of(0);
    if (v.config.replan_tours) v.stops.resize(std::min(v.stop_i, v.stops.size()));
    v.stops.insert(v.stops.end(), own.begin(), own.end());
  }
  CoverageTeamLedger& t = v.team;
  for (std::size_t k = 0; k < sharing.size(); ++k) {
    const std::string& member = sharing[k];
    std::vector<msg::Stop> add = stops_of(k + first_member);
    const auto pending = t.tours.find(member);
    if (!v.config.replan_tours && pending != t.tours.end()) {
      // Not yet acknowledged: resent with the new views after its own.
      pending->second.id = v.views.plans;
      pending->second.map_entries = t.map_share.LogSize();
      pending->second.stops.insert(pending->second.stops.end(), add.begin(), add.end());
      continue;
    }
    if (!v.config.replan_tours && add.empty()) continue;
    msg::Tour tour;
    tour.id = v.views.plans;
    tour.map_entries = t.map_share.LogSize();
    const auto given = t.given.find(member);
    const std::size_t held = given != t.given.end() ? given->second.size() : 0;
    tour.from_view = static_cast<std::uint32_t>(v.config.replan_tours ? ViewsDone(v, member) : held);
    tour.stops = std::move(add);
    t.tours[member] = std::move(tour);
  }
}

}  // namespace

std::vector<msg::Stop> NewViews(CoverageVehicle& v) {
  std::vector<OrientedBox> mine;
  for (const BoxCluster& c : v.clusters) {
    for (const int b : c.boxes) mine.push_back(v.boxes[static_cast<std::size_t>(b)]);
  }
  PlannedViews& planned = v.views;
  std::vector<SurfaceVoxel> fresh;
  for (const SurfaceVoxel& s : ExtractSurface(*v.map, mine)) {
    if (!std::binary_search(planned.covered.begin(), planned.covered.end(), s.voxel)) fresh.push_back(s);
  }
  ViewParams p;
  p.standoff_m = v.config.standoff_share * v.d1_m;
  p.max_depth_m = v.config.max_view_depth_share * v.d1_m;
  p.min_depth_m = v.config.min_view_depth_m;
  p.max_incidence_rad = DegToRad(v.config.max_incidence_deg);
  p.half_hfov_rad = DegToRad(40.0 - v.config.fov_margin_deg);
  p.half_vfov_rad = DegToRad(30.0 - v.config.fov_margin_deg);
  p.max_pitch_rad = kGimbalPitchLimit_rad;
  p.candidate_stride_voxels = v.config.candidate_stride_voxels;
  p.min_new_coverage = v.config.min_new_coverage;
  if (v.config.view_tilt_max_deg > 0.0) {
    p.tilt_rad = {DegToRad(0.5 * v.config.view_tilt_max_deg), DegToRad(v.config.view_tilt_max_deg)};
  }
  // Surface mapped since the last plan that the views planned before see already (it lies next to what
  // they were planned for) needs no view of its own.
  const std::vector<char> seen = SeenByAny(*v.map, fresh, planned.planned, p);
  std::vector<SurfaceVoxel> surface;
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    if (seen[i] != 0) {
      planned.covered.push_back(fresh[i].voxel);
    } else {
      surface.push_back(fresh[i]);
    }
  }
  const std::vector<View> candidates = CandidateViews(*v.map, surface, p);
  const std::vector<int> chosen = GreedyCover(candidates, static_cast<int>(surface.size()), p.min_new_coverage);
  // A view whose new surface is a small share of its footprint at the stand-off waits in the reserve
  // until the team has time for it.
  const double footprint_voxels =
      1.678 * 1.155 * p.standoff_m * p.standoff_m / (v.config.voxel_size_m * v.config.voxel_size_m);
  const double main_gain = v.config.main_view_share * footprint_voxels;
  std::vector<char> taken(surface.size(), 0);
  std::vector<msg::Stop> views;
  for (const int c : chosen) {
    const View& view = candidates[static_cast<std::size_t>(c)];
    int gain = 0;
    for (const int j : view.covers) {
      gain += taken[static_cast<std::size_t>(j)] == 0 ? 1 : 0;
      taken[static_cast<std::size_t>(j)] = 1;
      planned.covered.push_back(surface[static_cast<std::size_t>(j)].voxel);
    }
    planned.planned.emplace_back(view.position_m, view.target_m);
    if (gain >= main_gain) {
      views.push_back(msg::Stop{view.position_m, view.target_m});
    } else {
      planned.reserve.push_back({msg::Stop{view.position_m, view.target_m}, gain});
    }
  }
  using Reserved = PlannedViews::Reserved;
  std::stable_sort(planned.reserve.begin(), planned.reserve.end(),
                   [](const Reserved& a, const Reserved& b) { return a.gain > b.gain; });
  std::sort(planned.covered.begin(), planned.covered.end());
  planned.covered.erase(std::unique(planned.covered.begin(), planned.covered.end()), planned.covered.end());
  return views;
}

std::size_t ViewsDone(const CoverageVehicle& v, const std::string& member) {
  const auto it = v.team.others.find(member);
  const auto given = v.team.given.find(member);
  if (it == v.team.others.end() || given == v.team.given.end()) return 0;
  return std::min<std::size_t>(it->second.views_done, given->second.size());
}

void PlanViews(CoverageVehicle& v, bool with_self, bool everyone) {
  ++v.views.plans;
  // Who shares this plan: the explorer itself once it has stopped mapping (`with_self`), and every
  // teammate (`everyone`: the explorer flies to those out of sight to deliver) or those in sight. With
  // re-planning, their views not yet done join the new ones and everything is shared again; without
  // it, the new views are appended to what each one holds.
  const std::vector<std::string> sharing = Sharers(v, everyone);
  if (!with_self && sharing.empty()) {
    --v.views.plans;
    return;  // nobody to hand views to: the surface stays for the next plan
  }
  std::vector<msg::Stop> pool = NewViews(v);
  if (v.config.replan_tours) AddViewsLeft(v, with_self, sharing, pool);
  AddReserveViews(v, with_self, sharing, pool);
  HandOut(v, with_self, sharing, pool);
}

void GiveUpDelivery(CoverageVehicle& v, const std::string& member) {
  const auto tour = v.team.tours.find(member);
  if (tour == v.team.tours.end()) return;
  const auto given = v.team.given.find(member);
  const std::size_t done = ViewsDone(v, member);
  for (const msg::Stop& s : tour->second.stops) {
    const bool held = given != v.team.given.end() &&
                      std::any_of(given->second.begin() + static_cast<std::ptrdiff_t>(done), given->second.end(),
                                  [&](const msg::Stop& h) { return SameStop(h, s); });
    if (!held) v.stops.push_back(s);
  }
  v.team.tours.erase(tour);
}

}  // namespace si::coverage
