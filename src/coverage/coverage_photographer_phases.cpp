// The photographer's phase handlers: on the ground until its explorer is heard with a map (and a tour,
// without following), then the climb, to the tour if it has one and the map it was planned on, else
// to following its explorer; and the tours its explorer sends.
#include <algorithm>
#include <optional>
#include <string>

#include "coverage/coverage_phases.h"
#include "coverage/coverage_takeoff.h"
#include "coverage/tour_update.h"

namespace si::coverage {

void PhotographerWait(CoverageVehicle& v, const sim::Observation& obs, sim::PlannerOutput& /*out*/) {
  const auto leader = v.team.others.find(v.team.leader);
  const bool leader_heard = leader != v.team.others.end() && v.now_s - leader->second.heard_s <= kHeardRecently_s;
  const bool ready = v.have_tour && v.map_acknowledged >= v.first_map_entries;
  if (v.TimeToGoHome(obs)) return;
  if (ready || (v.config.follow_distance_m > 0.0 && leader_heard && v.map_acknowledged > 0)) {
    EnterPhase(v, CoveragePhase::kTakeoff);
  } else if (v.now_s - v.phase_started_s > v.config.wait_max_s) {
    // Its explorer not heard with a map: up, and toward its team's boxes (StepFollow).
    EnterPhase(v, CoveragePhase::kTakeoff);
  }
}

void PhotographerTakeoff(CoverageVehicle& v, const sim::Observation& /*obs*/, sim::PlannerOutput& out) {
  if (!StepTakeoff(v, out)) return;
  const bool ready = v.have_tour && v.map_acknowledged >= v.first_map_entries;
  EnterPhase(v, ready ? CoveragePhase::kTour : CoveragePhase::kFollow);
}

void TakeTour(CoverageVehicle& v, const std::string& from, const msg::Tour& t, sim::PlannerOutput& out) {
  if (v.team.leader.empty() || from != v.team.leader) return;
  if (t.id > v.last_tour_id) {  // repeats of a tour already taken change nothing
    if (!v.have_tour) v.first_map_entries = t.map_entries;
    v.have_tour = true;
    v.last_tour_id = t.id;
    v.applied_done = static_cast<std::uint32_t>(std::min(v.stop_i, v.stops.size()));
    const std::optional<msg::Stop> current =
        v.stop_i < v.stops.size() ? std::optional<msg::Stop>(v.stops[v.stop_i]) : std::nullopt;
    v.stops = ApplyTour(v.stops, v.stop_i, t.from_view, t.stops);
    if (v.stop_i < v.stops.size() && (!current || !SameStop(*current, v.stops[v.stop_i]))) {
      v.stop_started_s = v.now_s;  // another view next: its clock starts now
      v.dwell_since_s.reset();
      v.pilot.ClearPath();
    }
  }
  if (t.id == v.last_tour_id) out.outbox.push_back(sim::Message{"", from, msg::TourAck{t.id, v.applied_done}});
}

}  // namespace si::coverage
