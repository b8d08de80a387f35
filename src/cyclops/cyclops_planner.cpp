#include "cyclops/cyclops_planner.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace si::cyclops {
namespace {

const std::vector<OrientedBox>& Boxes(const sim::Observation& obs) {
  static const std::vector<OrientedBox> none;
  return obs.boxes != nullptr ? *obs.boxes : none;
}

}  // namespace

sim::PlannerOutput CyclopsGcsPlanner::Tick(const sim::Observation& obs) {
  sim::PlannerOutput out;
  for (const auto& m : obs.inbox) {
    if (const auto* p = m.payload.As<msg::Position>(); p != nullptr && !lattice_) heard_m_.push_back(p->position_m);
    if (const auto* b = m.payload.As<msg::BlockedList>(); b != nullptr && b->from_explorer && !b->cells.empty()) {
      newest_ = *b;
    }
  }
  // The spawns are heard in the first period; the lattice is fixed after it.
  if (!lattice_ && obs.time_s >= config_.gcs_period_s) {
    std::vector<Vec3> points = heard_m_;
    points.push_back(obs.state.position_m);
    lattice_ = MakeLattice(Boxes(obs), points, config_.grid_m, config_.world_margin_m, config_.floor_z_m);
  }
  if (lattice_ && obs.time_s >= next_send_s_) {
    next_send_s_ = obs.time_s + config_.gcs_period_s;
    out.outbox.push_back({"", sim::kBroadcast, msg::Lattice{*lattice_, obs.state.position_m}});
    if (newest_) {
      msg::BlockedList relay = *newest_;
      relay.from_explorer = false;
      out.outbox.push_back({"", sim::kBroadcast, std::move(relay)});
    }
  }
  return out;
}

CyclopsVehiclePlanner::CyclopsVehiclePlanner(const CyclopsConfig& config, std::string name, sim::NodeRole role)
    : config_(config), name_(std::move(name)), role_(role) {}

void CyclopsVehiclePlanner::Share(const sim::Observation& obs, std::vector<sim::Message>& outbox) {
  if (obs.time_s >= next_position_s_) {
    next_position_s_ = obs.time_s + config_.position_period_s;
    outbox.push_back({"", sim::kBroadcast, msg::Position{obs.state.position_m}});
  }
  if (role_ != sim::NodeRole::kExplorer) return;
  if (obs.time_s >= next_escape_send_s_ && obs.time_s < config_.escape_map_send_until_s && !escape_.Empty()) {
    next_escape_send_s_ = obs.time_s + config_.escape_map_period_s;
    outbox.push_back({"", sim::kBroadcast, escape_.Encode()});
  }
  if (!lattice_ || obs.time_s < next_broadcast_s_) return;
  next_broadcast_s_ = obs.time_s + config_.broadcast_period_s;
  // While mapping: every period. Afterwards: when enough of its own voxels changed.
  const bool mapping = phase_ == Phase::kMapping;
  if (blocked_cells_.empty() || (!mapping && changes_since_sent_ <= config_.merged_change_voxels)) return;
  changes_since_sent_ = 0;
  outbox.push_back({"", sim::kBroadcast, msg::BlockedList{*lattice_, true, blocked_cells_, seen_cells_}});
}

std::vector<Vec3> CyclopsVehiclePlanner::MappingRoute(const sim::Observation& obs) const {
  // The world box, shrunk on the sides (never past its middle).
  const Vec3 lo = lattice_->origin_m;
  const Vec3 hi = lo + lattice_->grid_m * Vec3(lattice_->size[0], lattice_->size[1], lattice_->size[2]);
  Vec3 a = lo;
  Vec3 b = hi;
  for (int k = 0; k < 2; ++k) {
    const double mid = 0.5 * (lo[k] + hi[k]);
    a[k] = std::min(lo[k] + config_.route_shrink_m, mid);
    b[k] = std::max(hi[k] - config_.route_shrink_m, mid);
  }
  const int along = (b.x() - a.x()) >= (b.y() - a.y()) ? 0 : 1;  // the longest horizontal side
  const int across = 1 - along;
  // Explorers alternate sides in roster order.
  int index = 0;
  if (obs.roster != nullptr) {
    for (const auto& node : *obs.roster) {
      if (node.name == name_) break;
      index += node.role == sim::NodeRole::kExplorer;
    }
  }
  const double side = index % 2 == 0 ? a[across] : b[across];
  const double z_mid = 0.5 * (a.z() + b.z());
  const double z_top = b.z() - 0.5 * lattice_->grid_m;
  auto point = [&](double u, double z) {
    Vec3 p;
    p[along] = u;
    p[across] = side;
    p.z() = z;
    return p;
  };
  const double u_mid = 0.5 * (a[along] + b[along]);
  if (b.z() - a.z() > b[along] - a[along]) return {point(u_mid, z_mid), point(u_mid, z_top)};  // tallest
  return {point(a[along], z_mid), point(b[along], z_mid), point(u_mid, z_top)};
}

std::vector<std::pair<std::string, Vec3>> CyclopsVehiclePlanner::InSight(const sim::Observation& obs) const {
  std::vector<std::pair<std::string, Vec3>> out;
  if (obs.roster == nullptr) return out;
  for (const auto& node : *obs.roster) {
    if (node.role == sim::NodeRole::kGcs || node.name == name_) continue;
    const auto it = peers_.find(node.name);
    if (it == peers_.end() || obs.time_s - it->second.heard_s > config_.in_sight_timeout_s) continue;
    out.emplace_back(node.name, it->second.position_m);
  }
  return out;
}

void CyclopsVehiclePlanner::StartTour(const sim::Observation& obs) {
  viewpoints_ = SurfaceViewpoints(*lattice_, blocked_, Boxes(obs));
  // The drones in sight and this one, in roster order; this drone's slot.
  std::vector<Vec3> starts;
  std::size_t slot = 0;
  const auto others = InSight(obs);
  std::size_t o = 0;
  if (obs.roster != nullptr) {
    for (const auto& node : *obs.roster) {
      if (node.name == name_) {
        slot = starts.size();
        starts.push_back(obs.state.position_m);
      } else if (o < others.size() && others[o].first == node.name) {
        starts.push_back(others[o++].second);
      }
    }
  }
  if (starts.empty()) starts.push_back(obs.state.position_m);
  tour_ = RoundRobinSplit(viewpoints_, starts)[slot];
  tour_index_ = 0;
  tour_moved_ = false;
  next_retry_s_ = obs.time_s + config_.retry_period_s;
}

void CyclopsVehiclePlanner::Aim(const sim::Observation& obs, sim::PlannerOutput& out) const {
  sim::GimbalCommand g;
  g.mode = sim::GimbalCommand::Mode::kAngle;
  const Viewpoint* nearest = nullptr;
  double best = 0.0;
  for (const auto& v : viewpoints_) {
    const double d2 = (v.position_m - obs.state.position_m).squaredNorm();
    if (nearest == nullptr || d2 < best) {
      nearest = &v;
      best = d2;
    }
  }
  if (nearest != nullptr) {
    const Vec3& n = nearest->normal;
    g.pitch = std::asin(std::clamp(n.z(), -1.0, 1.0));  // positive pitch looks down
    if (out.setpoint && std::hypot(n.x(), n.y()) > 0.5) out.setpoint->yaw_rad = std::atan2(-n.y(), -n.x());
  } else if (out.setpoint && std::hypot(out.setpoint->velocity_mps.x(), out.setpoint->velocity_mps.y()) > 0.5) {
    out.setpoint->yaw_rad = std::atan2(out.setpoint->velocity_mps.y(), out.setpoint->velocity_mps.x());
  }
  out.gimbal = g;
}

Vec3 CyclopsVehiclePlanner::HomePoint(const sim::Observation& obs) const {
  Vec3 home = *start_m_;
  if (gcs_m_ && (*gcs_m_ - obs.state.position_m).norm() < (home - obs.state.position_m).norm()) home = *gcs_m_;
  return home;
}

double CyclopsVehiclePlanner::HomeWay_s(const sim::Observation& obs) {
  if (phase_ == Phase::kHome || config_.home_way_factor <= 0.0) return 0.0;
  const int home = lattice_->NearestCell(HomePoint(obs));
  const Vec3 to = lattice_->Centre(home) - obs.state.position_m;
  const double way_m = to.lpNorm<1>();
  // Ours: the way the stepping would take now (this tick's overlay: blocked, unseen, dead ends, the
  // drones in sight), once a second; the straight-line guess alone left drones on a long detour home
  // when the time was up (random:1).
  if (obs.time_s >= next_home_path_s_ && !overlay_.empty()) {
    next_home_path_s_ = obs.time_s + 1.0;
    const std::optional<int> steps = PathSteps(*lattice_, overlay_, lattice_->NearestCell(obs.state.position_m), home);
    home_path_m_ = steps ? *steps * lattice_->grid_m : 0.0;
  }
  const double longest_m = std::max(config_.home_way_factor * way_m, home_path_m_);
  const double speed =
      role_ == sim::NodeRole::kExplorer ? config_.explorer_speed_floor_mps : config_.photographer_speed_floor_mps;
  return longest_m / speed;
}

sim::PlannerOutput CyclopsVehiclePlanner::Hold(const sim::Observation& obs) {
  if (!hold_m_) hold_m_ = obs.state.position_m;
  sim::PlannerOutput out;
  out.setpoint = sim::Setpoint::HoldAt(*hold_m_, obs.state.yaw_rad);
  return out;
}

bool CyclopsVehiclePlanner::MapStep(const sim::Observation& obs, sim::PlannerOutput& out) {
  while (route_index_ < route_.size()) {
    const int goal = lattice_->NearestCell(route_[route_index_]);
    if ((lattice_->Centre(goal) - obs.state.position_m).norm() < config_.arrival_radius_m) {
      ++route_index_;
      continue;
    }
    if (auto sp = Step(obs, goal, config_.mapping_speed_mps)) {
      out.setpoint = sp;
      hold_m_.reset();
      break;
    }
    ++route_index_;  // cut off: the next route point
  }
  status_ = fmt::format("map: route point {}/{}", std::min(route_index_ + 1, route_.size()), route_.size());
  if (route_index_ >= route_.size()) {
    phase_ = Phase::kTouring;
    StartTour(obs);
  }
  const bool stuck = !out.setpoint;
  if (!out.setpoint) out = Hold(obs);
  return stuck;
}

bool CyclopsVehiclePlanner::TourStep(const sim::Observation& obs, sim::PlannerOutput& out) {
  const bool explorer = role_ == sim::NodeRole::kExplorer;
  const double first = explorer ? config_.explorer_tour_speed_mps : config_.photographer_tour_speed_mps;
  const double floor = explorer ? config_.explorer_speed_floor_mps : config_.photographer_speed_floor_mps;
  const double speed = std::max(floor, first - config_.speed_step_mps * std::min(tours_done_, 2));
  int tries = 0;
  while (tour_index_ < tour_.size() && tries++ < 16) {
    const Viewpoint& v = viewpoints_[tour_[tour_index_]];
    if ((v.position_m - obs.state.position_m).norm() < config_.arrival_radius_m) {
      ++tour_index_;
      continue;
    }
    if (auto sp = Step(obs, v.cell, speed)) {
      out.setpoint = sp;
      hold_m_.reset();
      break;
    }
    ++tour_index_;  // blocked or cut off: skipped
  }
  if (out.setpoint) tour_moved_ = true;
  if (tour_index_ >= tour_.size()) {
    // A tour whose every viewpoint was cut off is not a tour done (ours: it was started again every
    // tick, slower each time); it is tried again after retry_period_s, like an empty one.
    if (!tour_.empty() && tour_moved_) {
      ++tours_done_;
      StartTour(obs);
    } else if (obs.time_s >= next_retry_s_) {
      StartTour(obs);
    }
  }
  const bool stuck = !out.setpoint;
  status_ = fmt::format("tour {}: viewpoint {}/{}", tours_done_ + 1, std::min(tour_index_ + 1, tour_.size()),
                        tour_.size());
  if (!out.setpoint) out = Hold(obs);
  return stuck;
}

bool CyclopsVehiclePlanner::HomeStep(const sim::Observation& obs, sim::PlannerOutput& out) {
  const bool explorer = role_ == sim::NodeRole::kExplorer;
  bool stuck = false;
  const int home = lattice_->NearestCell(HomePoint(obs));
  if (at_home_ || (lattice_->Centre(home) - obs.state.position_m).norm() < config_.arrival_radius_m) {
    // There: hold where it entered the arrival radius, to the end. Going back to the stepping when
    // an overshoot carried it out of the radius set a new hold point each time it came back in,
    // again and again (random:20, still moving at the end). Not the cell's centre: drones whose
    // homes share a cell would hold the same point (cranes: two collided).
    if (!at_home_) hold_m_.reset();
    at_home_ = true;
    out = Hold(obs);
  } else if (auto sp = Step(obs, home,
                            explorer ? config_.explorer_tour_speed_mps : config_.photographer_tour_speed_mps)) {
    out.setpoint = sp;
    hold_m_.reset();
  } else {
    stuck = true;
    out = Hold(obs);
  }
  status_ = "home";
  return stuck;
}

sim::PlannerOutput CyclopsVehiclePlanner::Tick(const sim::Observation& obs) {
  if (!start_m_) {
    start_m_ = obs.state.position_m;
    escape_ = EscapeMap(*start_m_, config_.escape_voxel_m, config_.escape_half_width_m, config_.escape_height_m);
    if (obs.roster != nullptr) {
      for (const auto& node : *obs.roster) {
        if (node.name == name_) break;
        vehicle_index_ += node.role != sim::NodeRole::kGcs;
      }
    }
  }
  ReadInbox(obs);
  if (!lattice_ && obs.time_s >= config_.lattice_wait_s) {
    AdoptLattice(
        MakeLattice(Boxes(obs), {obs.state.position_m}, config_.grid_m, config_.world_margin_m, config_.floor_z_m));
  }
  Integrate(obs);
  std::vector<sim::Message> outbox;
  Share(obs, outbox);

  if (phase_ == Phase::kWaitLattice && lattice_) {
    if (role_ == sim::NodeRole::kExplorer) {
      route_ = MappingRoute(obs);
      phase_ = Phase::kMapping;
    } else {
      phase_ = Phase::kWaitMap;
    }
  }
  if (phase_ == Phase::kWaitMap && !wait_map_since_s_) wait_map_since_s_ = obs.time_s;
  // A blocked list, or (ours) none by map_wait_s: tour on what it knows (the escape map, its seen cells).
  if (phase_ == Phase::kWaitMap && (!blocked_cells_.empty() || obs.time_s >= *wait_map_since_s_ + config_.map_wait_s)) {
    phase_ = Phase::kTouring;
    StartTour(obs);
  }
  if (obs.time_limit_s > 0.0 && obs.mission_time_s > 0.0 && lattice_ &&
      obs.time_limit_s - obs.mission_time_s < config_.home_before_end_s + HomeWay_s(obs)) {
    phase_ = Phase::kHome;
  }

  // Who is in sight and the overlay they make: the same for every goal tried this tick.
  in_sight_ = InSight(obs);
  if (lattice_) BuildOverlay(obs);

  sim::PlannerOutput out;
  bool stuck = false;  // no lattice step toward anything this tick
  switch (phase_) {
    case Phase::kWaitLattice:
    case Phase::kWaitMap:
      out = Hold(obs);
      status_ = phase_ == Phase::kWaitLattice ? "wait for the lattice" : "wait for a blocked list";
      break;
    case Phase::kMapping:
      stuck = MapStep(obs, out);
      break;
    case Phase::kTouring:
      stuck = TourStep(obs, out);
      break;
    case Phase::kHome:
      stuck = HomeStep(obs, out);
      break;
  }
  if (!stuck) {
    stuck_since_s_.reset();
  } else if (!stuck_since_s_) {
    stuck_since_s_ = obs.time_s;
  }
  Aim(obs, out);
  out.outbox = std::move(outbox);
  out.status = status_;
  return out;
}

}  // namespace si::cyclops
