#pragma once
// Simulated time is an integer tick count: one tick is one 2.5 ms physics step. Every other rate is a
// whole number of ticks, so the order of events never depends on floating-point time.

#include <cstdint>

namespace si::sim {

using Tick = std::int64_t;

constexpr Tick kTicksPerSecond = 400;  // 2.5 ms physics step
constexpr double kPhysicsStep_s = 1.0 / static_cast<double>(kTicksPerSecond);

constexpr Tick kControllerPeriodTicks = 20;  // 20 Hz
constexpr Tick kGimbalPeriodTicks = 20;      // 20 Hz
constexpr Tick kLidarPeriodTicks = 40;       // 10 Hz
constexpr Tick kCapturePeriodTicks = 40;     // a capture every 0.1 s
constexpr Tick kTopologyPeriodTicks = 8;     // 50 Hz
constexpr Tick kReplayPeriodTicks = 40;      // 10 Hz frames
constexpr Tick kTimelinePeriodTicks = 400;   // 1 Hz score timeline
constexpr Tick kCommandTimeoutTicks = 40;    // no command for > 0.1 s: hold

constexpr double TicksToSeconds(Tick t) { return static_cast<double>(t) / static_cast<double>(kTicksPerSecond); }
// Rounds to the nearest tick.
constexpr Tick SecondsToTicks(double s) {
  return static_cast<Tick>(s * static_cast<double>(kTicksPerSecond) + (s >= 0 ? 0.5 : -0.5));
}

}  // namespace si::sim
