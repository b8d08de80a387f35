#include "coverage/coverage_vehicle_state.h"

#include <algorithm>

namespace si::coverage {

bool Mapping(CoveragePhase p) {
  using P = CoveragePhase;
  return p == P::kTakeoff || p == P::kMap || p == P::kPlan || p == P::kDeliver;
}

bool CoverageVehicle::Airborne() const {
  using P = CoveragePhase;
  return phase == P::kTakeoff || phase == P::kMap || phase == P::kPlan || phase == P::kDeliver || phase == P::kTour ||
         phase == P::kUpload || phase == P::kFollow || phase == P::kProbe;
}

namespace {

// The way home of `way_m` at two thirds of the transit speed (turns, slowing down, waiting for others),
// and a margin that grows with the mission (longer missions spread further out).
double HomeEta_s(const CoverageConfig& config, double way_m, double time_limit_s) {
  return 1.5 * way_m / config.transit_speed_mps + config.home_margin_s + config.home_margin_share * time_limit_s;
}

}  // namespace

bool CoverageVehicle::HomeWayMatters(const sim::Observation& obs) const {
  if (!(obs.time_limit_s > 0.0) || obs.mission_time_s <= 0.0) return false;
  const double eta_s = HomeEta_s(config, 2.0 * (position_m - home_m).norm(), obs.time_limit_s);
  return obs.mission_time_s + eta_s >= obs.time_limit_s;
}

bool CoverageVehicle::TimeToGoHome(const sim::Observation& obs) const {
  if (!(obs.time_limit_s > 0.0) || obs.mission_time_s <= 0.0) return false;
  const double way_m = std::max((position_m - home_m).norm(), home_way_m.value_or(0.0));
  const double eta_s = HomeEta_s(config, way_m, obs.time_limit_s);
  return obs.mission_time_s + eta_s >= obs.time_limit_s;
}

void EnterPhase(CoverageVehicle& v, CoveragePhase p) {
  v.phase = p;
  v.phase_started_s = v.now_s;
  v.pilot.ClearPath();
  v.pilot.ForgetFailedPlans();
  if (p == CoveragePhase::kTour) v.stop_started_s = v.now_s;  // the current view's clock starts again
}

}  // namespace si::coverage
