#pragma once
// Keeping vehicles apart, for any strategy whose vehicles hear where the others are (their position
// reports). Roster order decides who gives way, so exactly one of two does and "waits for" never forms
// a cycle (as search/priority.h argues for roles and names):
//  - within separation_m of a vehicle earlier in the roster (its report extrapolated by its velocity):
//    back away from it, straight or turned 45 / 90 degrees or up or down, the first of these a short
//    step of which stays flyable; hold when none does (optionally only when heading toward it);
//  - heading toward a vehicle later in the roster within yield_share x separation_m: hold for it to
//    give way, and after give_way_patience_s (it may have no way back) back away too.
// A plain object: the planner gives it what it heard and where it wants to go, and flies what it says.

#include <cstddef>
#include <functional>
#include <optional>
#include <span>

#include "core/math.h"

namespace si::search {

struct SeparationConfig {
  double separation_m = 6.0;
  double yield_share = 0.6;           // of separation_m: how near a later vehicle makes this one hold
  double heard_within_s = 1.5;        // older reports are ignored
  double give_way_patience_s = 4.0;
  double back_off_speed_mps = 1.5;
  double back_off_check_from_m = 0.5;  // the step checked for flyability: from here to back_off_check_to_m
  double back_off_check_to_m = 1.5;
  // With no flyable way back from an earlier vehicle: hold only when heading toward it (else fly on),
  // rather than always (a follower behind a waiting vehicle would otherwise wait with it for good).
  bool hold_only_toward = false;
};

struct Neighbour {
  std::size_t roster_index = 0;
  Vec3 position_m = Vec3::Zero();
  Vec3 velocity_mps = Vec3::Zero();
  double heard_s = 0.0;
};

struct SeparationAction {
  enum class Kind { kKeep, kHold, kBackAway };
  Kind kind = Kind::kKeep;
  Vec3 velocity_mps = Vec3::Zero();  // kBackAway: fly this (velocity mode)
};

// flyable(from, to): true when the straight segment may be flown.
using SegmentFlyable = std::function<bool(const Vec3& from_m, const Vec3& to_m)>;

class SeparationKeeper {
 public:
  explicit SeparationKeeper(const SeparationConfig& config = {}) : config_(config) {}
  [[nodiscard]] const SeparationConfig& config() const { return config_; }

  // Forget a wait in progress (the planner is not moving: on the ground, taking off, waiting).
  void Reset() { gave_way_since_s_.reset(); }

  // What to fly instead of the planner's own command, heading along `heading` (any length; zero: not
  // moving). The neighbours are taken in the order given; the first one in range decides.
  SeparationAction Decide(double now_s, const Vec3& position_m, const Vec3& heading, std::size_t own_index,
                          std::span<const Neighbour> neighbours, const SegmentFlyable& flyable);

 private:
  std::optional<Vec3> BackAwayVelocity(const Vec3& position_m, const Vec3& away,
                                       const SegmentFlyable& flyable) const;

  SeparationConfig config_;
  std::optional<double> gave_way_since_s_;
};

}  // namespace si::search
