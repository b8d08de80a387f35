#include "search/separation.h"

#include <cmath>

namespace si::search {

std::optional<Vec3> SeparationKeeper::BackAwayVelocity(const Vec3& position_m, const Vec3& away,
                                                       const SegmentFlyable& flyable) const {
  const Vec3 flat_raw(away.x(), away.y(), 0.0);
  const Vec3 flat = flat_raw.norm() > 1e-6 ? Vec3(flat_raw.normalized()) : Vec3(Vec3::UnitX());
  const auto turned = [&](double deg) {
    const double a = DegToRad(deg);
    return Vec3(flat.x() * std::cos(a) - flat.y() * std::sin(a), flat.x() * std::sin(a) + flat.y() * std::cos(a), 0.0);
  };
  const Vec3 candidates[] = {away, turned(45), turned(-45), turned(90), turned(-90), Vec3::UnitZ(), -Vec3::UnitZ()};
  for (const Vec3& c : candidates) {
    const Vec3 d = c.normalized();
    if (!flyable(position_m + d * config_.back_off_check_from_m, position_m + d * config_.back_off_check_to_m)) continue;
    return Vec3(d * config_.back_off_speed_mps);
  }
  return std::nullopt;
}

SeparationAction SeparationKeeper::Decide(double now_s, const Vec3& position_m, const Vec3& heading,
                                          std::size_t own_index, std::span<const Neighbour> neighbours,
                                          const SegmentFlyable& flyable) {
  for (const Neighbour& o : neighbours) {
    const double age_s = now_s - o.heard_s;
    if (age_s > config_.heard_within_s || o.roster_index == own_index) continue;
    const Vec3 to = o.position_m + o.velocity_mps * age_s - position_m;
    const double d = to.norm();
    if (d >= config_.separation_m || d < 1e-6) continue;
    if (o.roster_index < own_index) {
      if (const auto v = BackAwayVelocity(position_m, -to / d, flyable)) {
        return SeparationAction{SeparationAction::Kind::kBackAway, *v};
      }
      if (config_.hold_only_toward && heading.dot(to) <= 0.0) continue;
      return SeparationAction{SeparationAction::Kind::kHold};
    }
    if (heading.dot(to) > 0.0 && d < config_.yield_share * config_.separation_m) {
      if (!gave_way_since_s_) gave_way_since_s_ = now_s;
      if (now_s - *gave_way_since_s_ > config_.give_way_patience_s) {
        if (const auto v = BackAwayVelocity(position_m, -to / d, flyable)) {
          return SeparationAction{SeparationAction::Kind::kBackAway, *v};
        }
      }
      return SeparationAction{SeparationAction::Kind::kHold};
    }
  }
  gave_way_since_s_.reset();
  return SeparationAction{};
}

}  // namespace si::search
