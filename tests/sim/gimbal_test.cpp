// The camera gimbal (docs/caric-rules.md §6): angle mode rate = clamp(20·(target − current),
// ±60°/s) with targets inside pitch ±80° / yaw ±90°, rate mode clamped to ±60°/s, hold on no command.

#include "sim/gimbal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/math.h"
#include "sim/clock.h"

namespace si::sim {
namespace {

constexpr double kTolerance_rad = 1e-12;

// The gimbal as the simulator drives it: Update every kGimbalPeriodTicks (20 Hz), Step every tick.
struct Driven {
  // Runs `seconds`; returns the largest |rate| seen (rad/s).
  double Run(const GimbalCommand* command, double seconds) {
    double max_rate = 0.0;
    const Tick end = tick + SecondsToTicks(seconds);
    for (; tick < end; ++tick) {
      if (tick % kGimbalPeriodTicks == 0) gimbal.Update(command, state);
      max_rate = std::max({max_rate, std::abs(state.pitch_rate_rps), std::abs(state.yaw_rate_rps)});
      gimbal.Step(kPhysicsStep_s, state);
    }
    return max_rate;
  }

  Gimbal gimbal{GimbalConfig{}};
  GimbalState state;
  Tick tick = 0;
};

GimbalCommand Angles(double pitch_deg, double yaw_deg) {
  return {.mode = GimbalCommand::Mode::kAngle, .pitch = DegToRad(pitch_deg), .yaw = DegToRad(yaw_deg)};
}

GimbalCommand Rates(double pitch_dps, double yaw_dps) {
  return {.mode = GimbalCommand::Mode::kRate, .pitch = DegToRad(pitch_dps), .yaw = DegToRad(yaw_dps)};
}

// One update by hand: errors of 2° and −0.5° give rates 20·2 = 40°/s and 20·(−0.5) = −10°/s, both
// inside ±60°/s; a 5° error would give 100°/s and is clamped to 60°/s.
TEST(GimbalAngleMode, RateIsGainTimesErrorClamped) {
  const Gimbal gimbal{GimbalConfig{}};
  GimbalState state;
  const GimbalCommand small = Angles(2.0, -0.5);
  gimbal.Update(&small, state);
  EXPECT_NEAR(state.pitch_rate_rps, DegToRad(40.0), kTolerance_rad);
  EXPECT_NEAR(state.yaw_rate_rps, DegToRad(-10.0), kTolerance_rad);

  const GimbalCommand large = Angles(5.0, -30.0);
  gimbal.Update(&large, state);
  EXPECT_NEAR(state.pitch_rate_rps, DegToRad(60.0), kTolerance_rad);
  EXPECT_NEAR(state.yaw_rate_rps, DegToRad(-60.0), kTolerance_rad);
}

// The law is first order: updated every physics step, e_{k+1} = e_k·(1 − 20·0.0025) = 0.95·e_k, so a
// 2° error is 1.9° after one step and 2·0.95^20 = 0.7170° after 20.
TEST(GimbalAngleMode, FirstOrderApproachWithGain20) {
  const Gimbal gimbal{GimbalConfig{}};
  GimbalState state;
  const GimbalCommand command = Angles(2.0, 0.0);
  gimbal.Update(&command, state);
  gimbal.Step(kPhysicsStep_s, state);
  EXPECT_NEAR(RadToDeg(state.pitch_rad), 2.0 - 1.9, 1e-12);
  for (int k = 1; k < 20; ++k) {
    gimbal.Update(&command, state);
    gimbal.Step(kPhysicsStep_s, state);
  }
  EXPECT_NEAR(2.0 - RadToDeg(state.pitch_rad), 2.0 * std::pow(0.95, 20), 1e-9);
}

// At its 20 Hz period the same law is dead-beat: 20 /s × 0.05 s = 1, so an error below 3° (the 60°/s
// limit for 0.05 s) is closed in exactly one period, and the next update commands zero.
TEST(GimbalAngleMode, SmallErrorClosedInOnePeriodAt20Hz) {
  Driven driven;
  const GimbalCommand command = Angles(2.5, -1.0);
  driven.Run(&command, 0.05);
  EXPECT_NEAR(driven.state.pitch_rad, DegToRad(2.5), 1e-12);
  EXPECT_NEAR(driven.state.yaw_rad, DegToRad(-1.0), 1e-12);
  driven.Run(&command, 0.05);
  EXPECT_NEAR(driven.state.pitch_rate_rps, 0.0, 1e-9);
  EXPECT_NEAR(driven.state.pitch_rad, DegToRad(2.5), 1e-12);
}

// A 30° target: 60°/s (3° a period) until the last period, so it is reached at 30/60 = 0.5 s, never
// faster than 60°/s.
TEST(GimbalAngleMode, LargeStepAtTheRateLimit) {
  Driven driven;
  const GimbalCommand command = Angles(30.0, 0.0);
  for (int period = 1; period <= 12; ++period) {
    const double max_rate = driven.Run(&command, 0.05);
    EXPECT_LE(max_rate, DegToRad(60.0) + kTolerance_rad);
    EXPECT_NEAR(RadToDeg(driven.state.pitch_rad), std::min(3.0 * period, 30.0), 1e-9) << "period " << period;
  }
}

// Targets beyond the limits are clamped: pitch 100° → 80°, yaw −120° → −90°; the angles never pass them.
TEST(GimbalAngleMode, TargetsClampedToTheLimits) {
  Driven driven;
  const GimbalCommand command = Angles(100.0, -120.0);
  double max_pitch = 0.0;
  double min_yaw = 0.0;
  for (int period = 0; period < 60; ++period) {
    driven.Run(&command, 0.05);
    max_pitch = std::max(max_pitch, driven.state.pitch_rad);
    min_yaw = std::min(min_yaw, driven.state.yaw_rad);
  }
  EXPECT_NEAR(driven.state.pitch_rad, DegToRad(80.0), 1e-9);
  EXPECT_NEAR(driven.state.yaw_rad, DegToRad(-90.0), 1e-9);
  EXPECT_LE(max_pitch, DegToRad(80.0));
  EXPECT_GE(min_yaw, DegToRad(-90.0));
}

// Rate mode: 100°/s is clamped to 60°/s; after 1 s the pitch is at 60°; −30°/s is passed as is.
TEST(GimbalRateMode, RatesClampedAndIntegrated) {
  Driven driven;
  const GimbalCommand command = Rates(100.0, -30.0);
  const double max_rate = driven.Run(&command, 1.0);
  EXPECT_NEAR(max_rate, DegToRad(60.0), kTolerance_rad);
  EXPECT_NEAR(RadToDeg(driven.state.pitch_rad), 60.0, 1e-9);
  EXPECT_NEAR(RadToDeg(driven.state.yaw_rad), -30.0, 1e-9);
  EXPECT_NEAR(driven.state.yaw_rate_rps, DegToRad(-30.0), kTolerance_rad);
}

// Driven into a limit, the angle stops there with its rate zeroed (until the next update asks again).
TEST(GimbalRateMode, StopsAtTheLimits) {
  Driven driven;
  const GimbalCommand command = Rates(-60.0, 60.0);
  driven.Run(&command, 2.0);  // 120° of travel asked on each axis
  EXPECT_EQ(driven.state.pitch_rad, DegToRad(-80.0));
  EXPECT_EQ(driven.state.yaw_rad, DegToRad(90.0));
  driven.gimbal.Step(kPhysicsStep_s, driven.state);
  EXPECT_EQ(driven.state.pitch_rate_rps, 0.0);
  EXPECT_EQ(driven.state.yaw_rate_rps, 0.0);
}

// No command (null, after the 0.1 s timeout): rates 0, the angles hold.
TEST(GimbalHold, NullCommandHoldsTheAngles) {
  Driven driven;
  const GimbalCommand command = Rates(20.0, -20.0);
  driven.Run(&command, 0.5);
  const double pitch = driven.state.pitch_rad;
  const double yaw = driven.state.yaw_rad;
  driven.Run(nullptr, 3.0);
  EXPECT_EQ(driven.state.pitch_rate_rps, 0.0);
  EXPECT_EQ(driven.state.yaw_rate_rps, 0.0);
  EXPECT_EQ(driven.state.pitch_rad, pitch);
  EXPECT_EQ(driven.state.yaw_rad, yaw);
}

}  // namespace
}  // namespace si::sim
