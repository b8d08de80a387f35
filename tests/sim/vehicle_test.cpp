// The vehicle controller and dynamics (docs/caric-rules.md §4): step responses against the
// ideal second-order curves, the acceleration and tilt clamps, holds, yaw, the ground and dead vehicles.

#include "sim/vehicle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "sim/clock.h"

namespace si::sim {
namespace {

constexpr double kG = kGravity_mps2;

// One vehicle flown as the simulator does: the controller every kControllerPeriodTicks, before the
// physics step of that tick.
struct Flight {
  explicit Flight(const VehicleModel& model, const Vec3& position_m = Vec3(0, 0, 10)) : dynamics(model) {
    state.position_m = position_m;
  }

  // Flies `seconds` with `setpoint` (null: no command). `after_step(t)` sees the state at time t.
  void Run(const Setpoint* setpoint, double seconds, const std::function<void(double)>& after_step = {},
           bool alive = true) {
    const Tick end = tick + SecondsToTicks(seconds);
    for (; tick < end; ++tick) {
      if (tick % kControllerPeriodTicks == 0) dynamics.Control(setpoint, state, controller);
      dynamics.Step(kPhysicsStep_s, alive, controller, state);
      if (after_step) after_step(TicksToSeconds(tick + 1));
    }
  }

  VehicleDynamics dynamics;
  VehicleState state;
  ControllerState controller;
  Tick tick = 0;
};

Setpoint PositionSetpoint(const Vec3& position_m, double yaw_rad = 0.0) {
  Setpoint s;
  s.position_m = position_m;
  s.yaw_rad = yaw_rad;
  return s;
}

VehicleModel WithoutIntegral(VehicleModel model) {
  model.k_integral = Vec3::Zero();
  return model;
}

// Unit step response of x'' = ω²(1 − x) − 2ζωx' from rest. Critically damped (ζ = 1):
// 1 − (1 + ωt)e^(−ωt). Overdamped: roots s1,2 = −ω(ζ ∓ sqrt(ζ² − 1)), x = 1 + (s2 e^(s1 t) − s1 e^(s2 t))/(s1 − s2).
double IdealStep(double omega, double zeta, double t) {
  if (zeta == 1.0) return 1.0 - (1.0 + omega * t) * std::exp(-omega * t);
  const double root = std::sqrt(zeta * zeta - 1.0);
  const double s1 = -omega * (zeta - root);
  const double s2 = -omega * (zeta + root);
  return 1.0 + (s2 * std::exp(s1 * t) - s1 * std::exp(s2 * t)) / (s1 - s2);
}

struct StepResult {
  double min_deviation = 0.0;  // min over the first 4 s of x(t) − ideal(t), as a fraction of the step
  double max_deviation = 0.0;
  double peak = 0.0;            // max of x(t)
  double worst_after_4s = 0.0;  // max |1 − x(t)| for t ≥ 4 s
  double final_error = 0.0;     // |1 − x| at the end
};

// A 1 m step along `axis` from hover at rest at (0, 0, 10), flown for `seconds`.
StepResult FlyStep(const VehicleModel& model, int axis, double seconds) {
  const double omega = axis == 2 ? model.omega_z : model.omega_xy;
  const double zeta = axis == 2 ? model.zeta_z : model.zeta_xy;
  Flight flight(model);
  Vec3 target = flight.state.position_m;
  target[axis] += 1.0;
  const Setpoint setpoint = PositionSetpoint(target);
  StepResult r;
  flight.Run(&setpoint, seconds, [&](double t) {
    const double x = flight.state.position_m[axis] - (target[axis] - 1.0);
    if (t <= 4.0) {
      r.min_deviation = std::min(r.min_deviation, x - IdealStep(omega, zeta, t));
      r.max_deviation = std::max(r.max_deviation, x - IdealStep(omega, zeta, t));
    } else {
      r.worst_after_4s = std::max(r.worst_after_4s, std::abs(1.0 - x));
    }
    r.peak = std::max(r.peak, x);
    r.final_error = std::abs(1.0 - x);
  });
  return r;
}

// Without the integral term the loop is the ideal second-order one delayed by the 20 Hz zero-order
// hold (0.025 s on average) and, horizontally, the 0.05 s tilt lag. A pure delay of 0.075 s would shift
// the critically damped curve by at most 0.075·ω/e (its steepest slope is ω/e at t = 1/ω): 0.055 m at
// ω = 2, 0.069 m at ω = 2.5; inside the loop the delay is partly corrected, so ±0.05 m holds (about
// 0.03–0.04 m is seen). Delays alone add no overshoot.
void ExpectMatchesIdealStep(const VehicleModel& model, int axis) {
  const StepResult r = FlyStep(WithoutIntegral(model), axis, 6.0);
  EXPECT_GT(r.min_deviation, -0.05);
  EXPECT_LT(r.max_deviation, 0.05);
  EXPECT_LT(r.peak, 1.005);
  EXPECT_LT(r.worst_after_4s, 0.02);
}

TEST(VehicleController, ExplorerXStepIsCriticallyDampedWithOmega2) { ExpectMatchesIdealStep(ExplorerModel(), 0); }

TEST(VehicleController, ExplorerYStepIsCriticallyDampedWithOmega2) { ExpectMatchesIdealStep(ExplorerModel(), 1); }

TEST(VehicleController, PhotographerXStepIsCriticallyDampedWithOmega2_5) {
  ExpectMatchesIdealStep(PhotographerModel(), 0);
}

// Vertical: ω 4, ζ 1.1, no tilt lag (the thrust is already vertical).
TEST(VehicleController, ZStepIsOverdampedWithOmega4Zeta1_1) { ExpectMatchesIdealStep(ExplorerModel(), 2); }

// With CARIC's integral (e_I summed once per 0.05 s tick, clamped to ±10): during a 1 m step the sum
// reaches the clamp within about 0.6 s (it grows by 20·∫(1 − x)dt, and ∫(1 − x)dt = 2ζ/ω = 1 s for the
// explorer in x), so it adds up to F = k_I·10 (0.3 m/s² in xy, 0.7 m/s² in z). The PD loop's response
// is monotone, so that extra push can move x beyond the PD response by at most F/ω²: 0.075 m (explorer
// xy), 0.048 m (photographer xy), 0.044 m (z). With no disturbance the sum must come back to 0, so
// the overshoot is real (about 6.5, 4.3 and 4.0 cm) and it decays with the loop's slow pole, the root
// of s³ + 2ζωs² + ω²s + k_I/0.05 = 0 nearest 0: −0.18 /s (explorer xy), −0.10 /s (photographer xy),
// −0.09 /s (z). The explorer is back within 2 cm after ~12 s; all are within 1 cm after 30 s.
void ExpectIntegralOvershootBounded(const VehicleModel& model, int axis) {
  const double omega = axis == 2 ? model.omega_z : model.omega_xy;
  const double bound = model.k_integral[axis] * 10.0 / (omega * omega);
  const StepResult r = FlyStep(model, axis, 30.0);
  EXPECT_GT(r.min_deviation, -0.05);
  EXPECT_LT(r.max_deviation, 0.05 + bound);
  EXPECT_GT(r.peak, 1.0 + 0.3 * bound);  // the integral does overshoot
  EXPECT_LT(r.peak, 1.0 + bound + 0.005);
  EXPECT_LT(r.final_error, 0.01);
}

TEST(VehicleController, ExplorerIntegralOvershootIsBounded) { ExpectIntegralOvershootBounded(ExplorerModel(), 0); }

TEST(VehicleController, PhotographerIntegralOvershootIsBounded) {
  ExpectIntegralOvershootBounded(PhotographerModel(), 0);
}

TEST(VehicleController, VerticalIntegralOvershootIsBounded) { ExpectIntegralOvershootBounded(ExplorerModel(), 2); }

TEST(VehicleController, IntegralIsClampedToTenPerAxis) {
  Flight flight(ExplorerModel());
  const Setpoint setpoint = PositionSetpoint(Vec3(-100, 3, 10.5));
  flight.Run(&setpoint, 2.0);
  // x: 40 ticks of about −100 m error; y: 40 ticks of about 3 m; z: 0.5 m errors that shrink fast.
  EXPECT_DOUBLE_EQ(flight.controller.position_error_integral.x(), -10.0);
  EXPECT_DOUBLE_EQ(flight.controller.position_error_integral.y(), 10.0);
  EXPECT_LT(flight.controller.position_error_integral.z(), 10.0);
}

TEST(VehicleController, HoverAtSetpointCommandsGravityCompensation) {
  const VehicleDynamics dynamics(ExplorerModel());
  VehicleState state;
  state.position_m = Vec3(1, 2, 3);
  ControllerState controller;
  const Setpoint setpoint = PositionSetpoint(state.position_m);
  dynamics.Control(&setpoint, state, controller);
  EXPECT_EQ(controller.commanded_acceleration_mps2, Vec3(0, 0, kG));
  EXPECT_FALSE(controller.holding);
}

// Explorer, 1000 m step in x: ω²·1000 = 4000 m/s² is clamped to 10 m/s², then the tilt limit
// tan 45° = 1 allows |a_h| ≤ a_z = g = 9.781 m/s²: the thrust (9.781, 0, 9.781) is at 45° exactly.
TEST(VehicleController, HugeStepSaturatesAtTheTiltLimit) {
  Flight flight(ExplorerModel());
  const Setpoint setpoint = PositionSetpoint(Vec3(1000, 0, 10));
  flight.Run(&setpoint, kPhysicsStep_s);
  EXPECT_NEAR(flight.controller.commanded_acceleration_mps2.x(), kG, 1e-9);
  EXPECT_EQ(flight.controller.commanded_acceleration_mps2.y(), 0.0);
  EXPECT_EQ(flight.controller.commanded_acceleration_mps2.z(), kG);

  // The actual pitch approaches 45° from below and never passes it; once there (5 time constants of
  // 0.05 s and more), the vehicle accelerates at g·tan 45° horizontally, holding its height (the z
  // loop corrects the small climb of the tilt transient).
  double max_pitch = 0.0;
  flight.Run(&setpoint, 2.0, [&](double) { max_pitch = std::max(max_pitch, flight.state.pitch_rad); });
  EXPECT_LE(max_pitch, DegToRad(45.0) + 1e-12);
  EXPECT_NEAR(flight.state.acceleration_mps2.x(), kG, 0.02 * kG);
  EXPECT_NEAR(flight.state.acceleration_mps2.z(), 0.0, 0.02 * kG);
  EXPECT_NEAR(flight.state.position_m.z(), 10.0, 0.05);
  // No speed limit: 2 s at about g.
  EXPECT_GT(flight.state.velocity_mps.x(), 1.9 * kG);
}

// Photographer: tan 55° = 1.428, so g·tan 55° = 13.97 m/s² > 10: the per-axis clamp wins and the
// thrust (10, 0, 9.781) is at atan(10/9.781) = 45.6° from vertical.
TEST(VehicleController, HorizontalAccelerationIsClampedAtTen) {
  Flight flight(PhotographerModel());
  const Setpoint setpoint = PositionSetpoint(Vec3(0, -1000, 10));
  flight.Run(&setpoint, kPhysicsStep_s);
  EXPECT_EQ(flight.controller.commanded_acceleration_mps2, Vec3(0, -10, kG));
  flight.Run(&setpoint, 1.0);
  // Roll right, toward −y; the z loop trims a_z a little around g as the thrust tilts.
  EXPECT_NEAR(flight.state.roll_rad, std::atan(10.0 / kG), 0.005);
  EXPECT_NEAR(flight.state.acceleration_mps2.y(), -10.0, 0.2);
}

// Vertical thrust clamps: ω_z²·1000 far exceeds both, so a_z = 2g (net +g) up and 0.3g (net −0.7g)
// down. The attitude stays level, so the net acceleration follows the very first step.
TEST(VehicleController, VerticalThrustIsClampedBetween0_3gAnd2g) {
  Flight up(ExplorerModel());
  const Setpoint above = PositionSetpoint(Vec3(0, 0, 1010));
  up.Run(&above, kPhysicsStep_s);
  EXPECT_EQ(up.controller.commanded_acceleration_mps2, Vec3(0, 0, 2.0 * kG));
  EXPECT_NEAR(up.state.acceleration_mps2.z(), kG, 1e-12);

  Flight down(ExplorerModel(), Vec3(0, 0, 500));
  const Setpoint below = PositionSetpoint(Vec3(0, 0, -500));
  double min_acceleration = 0.0;
  down.Run(&below, 1.0,
           [&](double) { min_acceleration = std::min(min_acceleration, down.state.acceleration_mps2.z()); });
  EXPECT_EQ(down.controller.commanded_acceleration_mps2, Vec3(0, 0, 0.3 * kG));
  EXPECT_NEAR(min_acceleration, -0.7 * kG, 1e-12);
  EXPECT_NEAR(down.state.acceleration_mps2.z(), -0.7 * kG, 1e-12);
}

// A pure velocity command (p = 0): the velocity loop x'' = 2ζω(v_r − v) converges at rate 2ζω
// (4 /s in xy, 8.8 /s in z): after 5 s the error is e^(−20) of the initial one.
TEST(VehicleController, VelocityCommandReachesTheVelocity) {
  Flight flight(ExplorerModel());
  Setpoint setpoint;
  setpoint.velocity_mps = Vec3(1.5, -1.0, 0.5);
  flight.Run(&setpoint, 5.0);
  EXPECT_LT((flight.state.velocity_mps - setpoint.velocity_mps).norm(), 1e-3);
  EXPECT_EQ(flight.controller.position_error_integral, Vec3::Zero());
  EXPECT_FALSE(flight.controller.holding);
}

// p = v = 0, a given: the acceleration is passed through, no damping.
TEST(VehicleController, AccelerationOnlyCommandIsFeedForward) {
  const VehicleDynamics dynamics(ExplorerModel());
  VehicleState state;
  state.position_m = Vec3(4, 5, 6);
  state.velocity_mps = Vec3(1, 1, 1);
  ControllerState controller;
  Setpoint setpoint;
  setpoint.acceleration_mps2 = Vec3(1, 0, -0.5);
  dynamics.Control(&setpoint, state, controller);
  EXPECT_EQ(controller.commanded_acceleration_mps2, Vec3(1, 0, kG - 0.5));
}

// A position with a zero velocity keeps the velocity term (damping toward v = 0): at p = p_r moving
// at 1 m/s in x, a_x = 2ζω(0 − 1) = −4 m/s², plus k_I·0.
TEST(VehicleController, PositionSetpointDampsVelocity) {
  const VehicleDynamics dynamics(ExplorerModel());
  VehicleState state;
  state.position_m = Vec3(4, 5, 6);
  state.velocity_mps = Vec3(1, 0, 0);
  ControllerState controller;
  const Setpoint setpoint = PositionSetpoint(state.position_m);
  dynamics.Control(&setpoint, state, controller);
  EXPECT_EQ(controller.commanded_acceleration_mps2, Vec3(-4, 0, kG));
}

TEST(VehicleHold, NoCommandStaysInPlace) {
  Flight flight(ExplorerModel(), Vec3(3, -2, 5));
  double drift = 0.0;
  flight.Run(nullptr, 10.0,
             [&](double) { drift = std::max(drift, (flight.state.position_m - Vec3(3, -2, 5)).norm()); });
  EXPECT_LT(drift, 0.01);
  EXPECT_TRUE(flight.controller.holding);
  EXPECT_EQ(flight.controller.hold_position_m, Vec3(3, -2, 5));
}

// Moving at (2, 1, 0) m/s when the commands stop: the hold position is where the hold started. The
// critically damped loop from x = 0, x' = v gives x(t) = v·t·e^(−ωt), whose largest value is
// |v|/(ω·e) = 2.236/(2·2.718) = 0.41 m; then it comes back to the hold position.
TEST(VehicleHold, HoldStartedWhileMovingReturnsToTheHoldPosition) {
  Flight flight(ExplorerModel());
  Setpoint cruise;
  cruise.velocity_mps = Vec3(2, 1, 0);
  flight.Run(&cruise, 3.0);
  const Vec3 where_commands_stopped = flight.state.position_m;
  double excursion = 0.0;
  flight.Run(nullptr, 20.0, [&](double) {
    excursion = std::max(excursion, (flight.state.position_m - where_commands_stopped).norm());
  });
  EXPECT_TRUE(flight.controller.holding);
  EXPECT_EQ(flight.controller.hold_position_m, where_commands_stopped);
  EXPECT_LT(excursion, std::sqrt(5.0) / (ExplorerModel().omega_xy * std::exp(1.0)) + 0.05);
  EXPECT_LT((flight.state.position_m - where_commands_stopped).norm(), 0.02);
  EXPECT_LT(flight.state.velocity_mps.norm(), 0.01);
}

// An all-zero setpoint holds the position where it started but tracks the setpoint's yaw.
TEST(VehicleHold, AllZeroSetpointHoldsPositionAndTracksYaw) {
  Flight flight(ExplorerModel(), Vec3(1, 1, 4));
  Setpoint setpoint;
  setpoint.yaw_rad = 1.0;
  flight.Run(&setpoint, 20.0);
  EXPECT_TRUE(flight.controller.holding);
  EXPECT_EQ(flight.controller.hold_position_m, Vec3(1, 1, 4));
  EXPECT_LT((flight.state.position_m - Vec3(1, 1, 4)).norm(), 1e-9);
  EXPECT_NEAR(flight.state.yaw_rad, 1.0, 0.01);
}

// Without commands the heading holds: zero yaw rate, whatever the error sum was.
TEST(VehicleHold, NoCommandHoldsTheHeading) {
  Flight flight(ExplorerModel());
  const Setpoint turn = PositionSetpoint(Vec3(0, 0, 10), 2.0);
  flight.Run(&turn, 0.5);
  const double yaw = flight.state.yaw_rad;
  flight.Run(nullptr, 2.0);
  EXPECT_EQ(flight.controller.commanded_yaw_rate_rps, 0.0);
  EXPECT_EQ(flight.state.yaw_rad, yaw);
}

// Yaw 0 → 90°: the first command is clamp(2·π/2 + 0.02·π/2, ±π/2) = π/2 (90°/s) and no command is
// ever faster. The error sum (clamped to ±10 rad) adds at most 0.02·10 = 0.2 rad/s, which the P term
// balances at an error of −0.1 rad: the overshoot is below 0.1 rad (about 0.084 rad is seen) and
// dies with the slow pole of e' = −2e − 0.4∫e (−0.225 /s).
TEST(VehicleYaw, RateLimitedAndReachesTarget) {
  Flight flight(ExplorerModel());
  const double target = kPi / 2;
  const Setpoint setpoint = PositionSetpoint(Vec3(0, 0, 10), target);
  flight.Run(&setpoint, kPhysicsStep_s);
  EXPECT_DOUBLE_EQ(flight.controller.commanded_yaw_rate_rps, DegToRad(90.0));
  double max_rate = 0.0;
  double max_yaw = 0.0;
  double yaw_at_1s = 0.0;
  flight.Run(&setpoint, 20.0, [&](double t) {
    max_rate = std::max(max_rate, std::abs(flight.controller.commanded_yaw_rate_rps));
    max_yaw = std::max(max_yaw, flight.state.yaw_rad);
    if (std::abs(t - 1.0) < 1e-9) yaw_at_1s = flight.state.yaw_rad;
  });
  EXPECT_LE(max_rate, DegToRad(90.0));
  EXPECT_GT(yaw_at_1s, target - 0.25);  // 90°/s for about 0.5 s, then the P term
  EXPECT_LT(max_yaw, target + 0.1);
  EXPECT_NEAR(flight.state.yaw_rad, target, 0.01);
  EXPECT_NEAR(flight.controller.yaw_error_integral, 0.0, 0.5);
  // The position does not move while turning.
  EXPECT_LT((flight.state.position_m - Vec3(0, 0, 10)).norm(), 1e-9);
}

// The error is wrapped: from 170° to −170° is a +20° turn, not −340°.
TEST(VehicleYaw, TurnsTheShortWay) {
  Flight flight(ExplorerModel());
  flight.state.yaw_rad = DegToRad(170.0);
  const Setpoint setpoint = PositionSetpoint(Vec3(0, 0, 10), DegToRad(-170.0));
  flight.Run(&setpoint, kPhysicsStep_s);
  EXPECT_NEAR(flight.controller.commanded_yaw_rate_rps, 2.0 * DegToRad(20.0) + 0.02 * DegToRad(20.0), 1e-12);
  flight.Run(&setpoint, 20.0);
  EXPECT_NEAR(WrapAngle(flight.state.yaw_rad - DegToRad(-170.0)), 0.0, 0.01);
}

// ω_W from the Euler rates must be the rotation between successive attitudes, R_{k+1}·R_kᵀ =
// exp([ω]·dt). The Euler rates are averages over the step while the axes they turn about are taken at
// its end, so the two differ by O(dt·|ω|²/2): under 1% of |ω| here (|ω| reaches about 11 rad/s in the
// first steps, where the 0.05 s tilt lag meets a sudden 2 m step).
TEST(VehicleDynamicsStep, AngularVelocityMatchesTheAttitudeChange) {
  Flight flight(ExplorerModel());
  const Setpoint setpoint = PositionSetpoint(Vec3(3, -2, 12), 1.0);
  double worst_relative = 0.0;
  Mat3 previous = flight.state.R_world_body();
  flight.Run(&setpoint, 1.5, [&](double) {
    const Mat3 current = flight.state.R_world_body();
    const Eigen::AngleAxisd delta(current * previous.transpose());
    const Vec3 omega_finite = delta.axis() * delta.angle() / kPhysicsStep_s;
    const double error = (omega_finite - flight.state.angular_velocity_W_rps).norm();
    worst_relative = std::max(worst_relative, error / (omega_finite.norm() + 1e-3));
    previous = current;
  });
  EXPECT_LT(worst_relative, 0.01);
}

// Resting on the ground (spawn height z = 0.1) with no command, or all zeros: a = g·e_z − g·e_z = 0.
TEST(VehicleGround, HoldOnTheGroundStaysOnTheGround) {
  for (const bool null_command : {true, false}) {
    Flight flight(ExplorerModel(), Vec3(0, 5, 0.1));
    const Setpoint zeros;
    flight.Run(null_command ? nullptr : &zeros, 10.0);
    EXPECT_EQ(flight.state.position_m, Vec3(0, 5, 0.1));
    EXPECT_EQ(flight.state.velocity_mps, Vec3::Zero());
  }
}

// A setpoint below the ground: the vehicle descends and stops at its resting height, no lower.
TEST(VehicleGround, NeverGoesBelowTheRestingHeight) {
  Flight flight(PhotographerModel(), Vec3(2, 2, 3));
  const Setpoint setpoint = PositionSetpoint(Vec3(2, 2, -5));
  double lowest = 3.0;
  flight.Run(&setpoint, 10.0, [&](double) { lowest = std::min(lowest, flight.state.position_m.z()); });
  EXPECT_EQ(lowest, 0.1);
  EXPECT_EQ(flight.state.position_m.z(), 0.1);
  EXPECT_EQ(flight.state.velocity_mps, Vec3::Zero());
}

// Up 2.9 m from the ground: the z integral saturates, so the climb overshoots by at most
// k_I,z·10/ω_z² = 0.7/16 = 0.044 m (see VerticalIntegralOvershootIsBounded) and settles slowly.
TEST(VehicleGround, TakesOffFromTheGround) {
  Flight flight(ExplorerModel(), Vec3(0, 5, 0.1));
  const Setpoint setpoint = PositionSetpoint(Vec3(0, 5, 3));
  double highest = 0.0;
  flight.Run(&setpoint, 30.0, [&](double) { highest = std::max(highest, flight.state.position_m.z()); });
  EXPECT_LT(highest, 3.0 + 0.044 + 0.005);
  EXPECT_NEAR(flight.state.position_m.z(), 3.0, 0.01);
}

// Thrust cut at 10 m: free fall. Semi-implicit Euler gives z_n = z_0 − g·dt²·n(n+1)/2, so after 1 s
// (n = 400) the fall is g·0.50125 = 4.9027 m vs ½g = 4.8905 m exactly. The ground is reached after
// sqrt(2·9.9/g) = 1.42 s; then it rests at z = 0.1.
TEST(VehicleDead, FallsAndRestsOnTheGround) {
  Flight flight(ExplorerModel());
  flight.state.velocity_mps = Vec3(1, 0, 0);
  flight.Run(nullptr, 1.0, {}, false);
  EXPECT_NEAR(flight.state.position_m.z(), 10.0 - kG * 0.50125, 1e-9);
  EXPECT_NEAR(flight.state.acceleration_mps2.z(), -kG, 1e-12);
  EXPECT_NEAR(flight.state.position_m.x(), 1.0, 1e-9);
  flight.Run(nullptr, 2.0, {}, false);
  EXPECT_EQ(flight.state.position_m.z(), 0.1);
  EXPECT_EQ(flight.state.velocity_mps, Vec3::Zero());
  const Vec3 resting = flight.state.position_m;
  flight.Run(nullptr, 5.0, {}, false);
  EXPECT_EQ(flight.state.position_m, resting);
}

// A dead vehicle ignores whatever the controller last commanded.
TEST(VehicleDead, ThrustIsCut) {
  Flight flight(ExplorerModel(), Vec3(0, 0, 50));
  const Setpoint climb = PositionSetpoint(Vec3(0, 0, 100));
  flight.Run(&climb, kPhysicsStep_s);
  flight.Run(&climb, 1.0, {}, false);
  EXPECT_NEAR(flight.state.acceleration_mps2.z(), -kG, 1e-12);
  EXPECT_EQ(flight.state.angular_velocity_W_rps, Vec3::Zero());
}

}  // namespace
}  // namespace si::sim
