#pragma once
// The `coverage` strategy's messages (the simulator moves them as opaque payloads, sim/messages.h).
// Map updates are map::MapUpdate / map::MapUpdateAck themselves.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/math.h"

namespace si::coverage::msg {

// Every vehicle, 5 Hz, and the GCS, 1 Hz: where it is, how it moves, what it does
// (CoveragePlanner::Phase).
struct Beacon {
  static constexpr const char* kTypeName = "coverage.beacon";
  Vec3 position_m = Vec3::Zero();
  Vec3 velocity_mps = Vec3::Zero();
  std::uint8_t phase = 0;
  std::uint16_t views_done = 0;  // of its tour (its explorer takes the rest over if it is lost)
  std::uint16_t views_left = 0;  // ... and how many it has still to do
  static constexpr std::uint8_t kNone = 255;
  std::uint8_t leader = kNone;       // a photographer: its explorer's roster index
  std::uint8_t lost_leader = kNone;  // ... and that of an explorer it left because it fell silent nearby
  [[nodiscard]] std::size_t EncodedSizeBytes() const { return 6 * 4 + 1 + 2 + 2 + 2; }
};

// One view: where to hold and what to aim the camera at.
struct Stop {
  Vec3 position_m = Vec3::Zero();
  Vec3 target_m = Vec3::Zero();
};

// Explorer -> a teammate: the views it is to fly from its `from_view`-th on (the count of views it had
// done when the explorer last heard it), in order; a newer tour replaces what an older one left
// (ApplyTour, tour_update.h). It may start once it has applied the explorer's map up to
// `map_entries` (the paths between views run through that map).
struct Tour {
  static constexpr const char* kTypeName = "coverage.tour";
  std::uint32_t id = 0;
  std::uint32_t map_entries = 0;
  std::uint32_t from_view = 0;
  std::vector<Stop> stops;
  [[nodiscard]] std::size_t EncodedSizeBytes() const { return 4 + 4 + 4 + 4 + stops.size() * 6 * 4; }
};

// A teammate -> its explorer, for each copy of a tour it receives: the tour's id and how many views it
// had done when it applied it (so that the explorer can apply the tour as it did, ApplyTour).
struct TourAck {
  static constexpr const char* kTypeName = "coverage.tour_ack";
  std::uint32_t id = 0;
  std::uint32_t done_when_applied = 0;
  [[nodiscard]] std::size_t EncodedSizeBytes() const { return 8; }
};

}  // namespace si::coverage::msg
