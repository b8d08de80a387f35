// The CARIC interface on the simulator, without ROS: command conversion, the ppcom router, and the
// bridge stepping a mission with commands as a CARIC node sends them.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bridge/caric_bridge.h"
#include "bridge/caric_commands.h"
#include "bridge/ppcom_router.h"
#include "scenario/builtin/builtin.h"

namespace si::bridge {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

TEST(CaricCommands, YawOfAQuaternionByHand) {
  // A rotation of 90 degrees about z: (0, 0, sin 45, cos 45).
  const double h = std::sqrt(0.5);
  EXPECT_NEAR(*YawOf({0, 0, h, h}), kPi / 2, 1e-12);
  EXPECT_NEAR(*YawOf({0, 0, 0, 1}), 0.0, 1e-12);
  // Yaw 30 degrees with pitch 10 and roll 5: the yaw survives the round trip through QuaternionOf.
  EXPECT_NEAR(*YawOf(QuaternionOf(DegToRad(30), DegToRad(10), DegToRad(5))), DegToRad(30), 1e-12);
  EXPECT_FALSE(YawOf({0, 0, 0, 0}).ok());  // not a rotation
  EXPECT_FALSE(YawOf({0, 0, kNan, 1}).ok());
}

TEST(CaricCommands, QuaternionOfYawPitchRollByHand) {
  // Pitch 90 degrees alone: (0, sin 45, 0, cos 45).
  const Quaternion q = QuaternionOf(0, kPi / 2, 0);
  EXPECT_NEAR(q.x, 0.0, 1e-12);
  EXPECT_NEAR(q.y, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(q.z, 0.0, 1e-12);
  EXPECT_NEAR(q.w, std::sqrt(0.5), 1e-12);
}

TEST(CaricCommands, TheFirstTrajectoryPointIsTheSetpoint) {
  TrajectoryCommand c;
  const double h = std::sqrt(0.5);
  c.points.push_back({Vec3(1, 2, 3), {0, 0, h, h}, Vec3(0.5, 0, 0), Vec3(0, 0, 0.1)});
  c.points.push_back({Vec3(9, 9, 9), {}, Vec3::Zero(), Vec3::Zero()});
  const auto s = ToSetpoint(c);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->position_m, Vec3(1, 2, 3));
  EXPECT_EQ(s->velocity_mps, Vec3(0.5, 0, 0));
  EXPECT_EQ(s->acceleration_mps2, Vec3(0, 0, 0.1));
  EXPECT_NEAR(s->yaw_rad, kPi / 2, 1e-12);
}

TEST(CaricCommands, MalformedCommandsAreErrorsThatSayWhy) {
  EXPECT_NE(ToSetpoint({}).error().message.find("no point"), std::string::npos);
  TrajectoryCommand nan;
  nan.points.push_back({Vec3(kNan, 0, 0), {}, Vec3::Zero(), Vec3::Zero()});
  EXPECT_NE(ToSetpoint(nan).error().message.find("non-finite"), std::string::npos);
  GimbalTwist unknown;
  unknown.linear = Vec3(0.5, 0.1, 0.2);
  EXPECT_NE(ToGimbalCommand(unknown).error().message.find("unknown gimbal mode"), std::string::npos);
  GimbalTwist bad_rate;
  bad_rate.linear = Vec3(-1, 0, 0);
  bad_rate.angular = Vec3(0, kNan, 0);
  EXPECT_FALSE(ToGimbalCommand(bad_rate).ok());
}

TEST(CaricCommands, GimbalAnglesAndRates) {
  GimbalTwist angle;
  angle.linear = Vec3(1, 0.3, -0.2);
  const auto a = ToGimbalCommand(angle);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->mode, sim::GimbalCommand::Mode::kAngle);
  EXPECT_EQ(a->pitch, 0.3);
  EXPECT_EQ(a->yaw, -0.2);
  GimbalTwist rate;
  rate.linear = Vec3(-1, 7, 7);  // ignored in rate mode
  rate.angular = Vec3(0, 0.1, 0.4);
  const auto r = ToGimbalCommand(rate);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->mode, sim::GimbalCommand::Mode::kRate);
  EXPECT_EQ(r->pitch, 0.1);
  EXPECT_EQ(r->yaw, 0.4);
}

TEST(PpcomRouter, RelaysToLinkedAliveTargetsNeverBackToTheSource) {
  PpcomRouter router({"gcs", "jurong", "raffles", "changi"});
  ASSERT_TRUE(router.Register("jurong", {"all"}, "/broadcast").ok());
  ASSERT_TRUE(router.Register("gcs", {"raffles", "changi", "raffles"}, "/task_assign").ok());
  EXPECT_FALSE(router.Register("nobody", {"all"}, "/x").ok());
  EXPECT_FALSE(router.Register("jurong", {"sentosa"}, "/x").ok());
  EXPECT_FALSE(router.Register("jurong", {}, "/x").ok());
  EXPECT_FALSE(router.Register("jurong", {"all"}, "").ok());

  sim::Topology topology;  // with `unlimited`, every pair of alive nodes is linked
  std::vector<sim::CommNode> nodes(4);
  nodes[2].alive = false;  // raffles is dead
  const RayCaster caster(TriangleMesh{});
  topology.Update(caster, nodes, true);
  const std::vector<bool> alive{true, true, false, true};
  EXPECT_EQ(router.Route("jurong", "/broadcast", topology, alive), (std::vector<std::size_t>{0, 3}));
  EXPECT_EQ(router.Route("gcs", "/task_assign", topology, alive), (std::vector<std::size_t>{3}));
  EXPECT_TRUE(router.Route("jurong", "/unregistered", topology, alive).empty());
  topology.Cut(1, 3);
  EXPECT_EQ(router.Route("jurong", "/broadcast", topology, alive), (std::vector<std::size_t>{0}));
  EXPECT_EQ(router.RelayTopic("/broadcast", 3), "/broadcast/changi");
}

std::unique_ptr<CaricBridge> TowersBridge(double time_limit_s) {
  static const auto scenario = [] {
    auto spec = MakeBuiltinScenario("towers");
    return std::move(*Scenario::Build(*spec));
  }();
  sim::MissionConfig config;
  config.fleet = sim::FleetSize{1, 1};
  config.time_limit_s = time_limit_s;
  auto bridge = CaricBridge::Make(*scenario, config);
  EXPECT_TRUE(bridge.ok());
  return std::move(*bridge);
}

TEST(CaricBridge, AVehicleFliesToItsTrajectoryAndIsSeenAsCaricPublishesIt) {
  auto bridge = TowersBridge(30.0);
  ASSERT_EQ(bridge->node_names().front(), "gcs");
  ASSERT_EQ(bridge->vehicle_count(), 2u);
  const Vec3 start = bridge->OdometryOf(0).position_m;
  TrajectoryCommand up;
  up.points.push_back({start + Vec3(0, 0, 5), {}, Vec3::Zero(), Vec3::Zero()});
  std::size_t scans = 0;
  for (int tick = 0; tick < 8 * 400; ++tick) {  // 8 s, the command resent at 20 Hz as a node would,
    // but for a gap of 0.3 s from 4 s on: the last command ages past 0.1 s for 0.2 s (80 ticks).
    if (tick % 20 == 0 && (tick < 1600 || tick >= 1720)) bridge->Trajectory(0, up);
    bridge->Step();
    scans += bridge->TakeScans(0).size();
    EXPECT_TRUE(bridge->TakeScans(1).empty());  // a photographer has no lidar
  }
  const Odometry o = bridge->OdometryOf(0);
  EXPECT_NEAR((o.position_m - (start + Vec3(0, 0, 5))).norm(), 0.0, 0.3);
  EXPECT_NEAR(o.stamp_s, 8.0, 1e-9);
  EXPECT_EQ(scans, 80u);  // 10 Hz
  // The mission clock started at the take-off: less than the whole limit is left.
  EXPECT_LT(bridge->TimeLeft_s(), 30.0);
  EXPECT_GT(bridge->TimeLeft_s(), 20.0);
  // Itself, the GCS and the photographer on the ground next to it are in its neighbour cloud.
  const std::vector<NeighbourRow> rows = bridge->NeighboursOf(0);
  ASSERT_FALSE(rows.empty());
  bool self = false;
  for (const NeighbourRow& r : rows) self = self || r.node == 1;
  EXPECT_TRUE(self);
  // Commanded from the first tick, the explorer went without a command for the 0.3 s gap less the
  // 0.1 s a command stays fresh: the commands of ticks 1580 (fresh through 1620), then 1720.
  EXPECT_EQ(bridge->counters(0).trajectories, 160u - 6u);
  EXPECT_EQ(bridge->counters(0).ticks_commanded, 8u * 400u);
  EXPECT_EQ(bridge->counters(0).ticks_without_command, 1720u - 1621u);
  // The photographer was never commanded: none of its ticks count.
  EXPECT_EQ(bridge->counters(1).ticks_commanded, 0u);
}

TEST(CaricBridge, PpcomMessagesCountAsSentByTheirSource) {
  auto bridge = TowersBridge(30.0);
  const std::string explorer = bridge->node_names()[1];
  bridge->CountPpcomSent(explorer, 100);
  bridge->CountPpcomSent(explorer, 20);
  bridge->CountPpcomSent("gcs", 50);       // the total only: the GCS is no vehicle of the result
  bridge->CountPpcomSent("nobody", 1000);  // not in the roster: ignored
  bridge->Step();
  const sim::MissionResult r = bridge->Result(0.0);
  ASSERT_EQ(r.vehicles.size(), 2u);
  EXPECT_EQ(r.vehicles[0].comm_bytes_sent, 120u);
  EXPECT_EQ(r.vehicles[0].messages_sent, 2u);
  EXPECT_EQ(r.vehicles[1].comm_bytes_sent, 0u);
  EXPECT_EQ(r.vehicles[1].messages_sent, 0u);
  EXPECT_EQ(r.comm_bytes, 170u);
}

TEST(CaricBridge, MalformedCommandsAreCountedAndTheVehicleHolds) {
  auto bridge = TowersBridge(30.0);
  const Vec3 start = bridge->OdometryOf(1).position_m;
  TrajectoryCommand nan;
  nan.points.push_back({Vec3(kNan, 0, 0), {}, Vec3::Zero(), Vec3::Zero()});
  GimbalTwist unknown;
  unknown.linear = Vec3(3, 0, 0);
  for (int tick = 0; tick < 400; ++tick) {
    if (tick % 20 == 0) {
      bridge->Trajectory(1, nan);
      bridge->Trajectory(1, TrajectoryCommand{});
      bridge->Gimbal(1, unknown);
    }
    bridge->Step();
  }
  EXPECT_EQ(bridge->counters(1).rejected, 60u);
  EXPECT_EQ(bridge->counters(1).trajectories, 0u);
  EXPECT_NEAR((bridge->OdometryOf(1).position_m - start).norm(), 0.0, 1e-6);
  const sim::MissionResult r = bridge->Result(1.0);
  std::size_t named = 0;
  for (const std::string& w : r.warnings) named += w.find("dropped") != std::string::npos ? 1 : 0;
  EXPECT_EQ(named, 6u);  // five kept, then one line with the total
}

TEST(CaricBridge, OfACommandFloodTheLatestIsFlownAndTheFloodIsCountedOnce) {
  auto bridge = TowersBridge(30.0);
  const Vec3 start = bridge->OdometryOf(0).position_m;
  auto to = [&](double up_m) {
    TrajectoryCommand c;
    c.points.push_back({start + Vec3(0, 0, up_m), {}, Vec3::Zero(), Vec3::Zero()});
    return c;
  };
  GimbalTwist level;
  level.linear = Vec3(1, 0, 0);
  for (int tick = 0; tick < 4 * 400; ++tick) {
    if (tick % 20 == 0) {
      // Every 50 ms a burst: 25 trajectories ending with "3 m up" before the first tick, 10 later (the
      // queue's depth: no flood), and 11 gimbal commands before tick 100 (a flood of the other topic).
      const int burst = tick == 0 ? 25 : 10;
      for (int k = 0; k < burst; ++k) bridge->Trajectory(0, to(k + 1 == burst ? 3.0 : 20.0));
      if (tick == 100) {
        for (int k = 0; k < 11; ++k) bridge->Gimbal(0, level);
      }
    }
    bridge->Step();
  }
  // Only the last of each burst was flown: the vehicle is 3 m up, never near 20 m.
  EXPECT_NEAR((bridge->OdometryOf(0).position_m - (start + Vec3(0, 0, 3))).norm(), 0.0, 0.3);
  const CommandCounters& c = bridge->counters(0);
  EXPECT_EQ(c.trajectories, 25u + 79u * 10u);
  EXPECT_EQ(c.gimbal_commands, 11u);
  EXPECT_EQ(c.superseded, 24u + 79u * 9u + 10u);
  EXPECT_EQ(c.flood_ticks, 2u);  // tick 0 (25 trajectories) and tick 100 (11 gimbal commands)
  const sim::MissionResult r = bridge->Result(1.0);
  std::size_t floods = 0, totals = 0;
  for (const std::string& w : r.warnings) {
    floods += w.find("floods its commands: 25 on one topic") != std::string::npos ? 1 : 0;
    totals += w.find("before 2 ticks; 745 commands superseded") != std::string::npos ? 1 : 0;
  }
  EXPECT_EQ(floods, 1u);  // warned at the first flood only
  EXPECT_EQ(totals, 1u);
}

TEST(CaricBridge, TheReplayShowsWhatTheNodeCommanded) {
  auto bridge = TowersBridge(30.0);
  TrajectoryCommand velocity;  // the baseline's far-away command: no position, 2 m/s towards the target
  velocity.points.push_back({Vec3::Zero(), {}, Vec3(2, 0, 0.5), Vec3::Zero()});
  bridge->Trajectory(0, velocity);
  TrajectoryCommand position;
  position.points.push_back({Vec3(12.25, -3, 7.75), {}, Vec3::Zero(), Vec3::Zero()});
  bridge->Trajectory(1, position);
  bridge->Step();
  EXPECT_EQ(bridge->state().vehicles[0].status, "v 2.00 0.00 0.50");
  EXPECT_EQ(bridge->state().vehicles[1].status, "p 12.2 -3.0 7.8");
  TrajectoryCommand both;
  both.points.push_back({Vec3(1, 2, 3), {}, Vec3(0, -1, 0), Vec3::Zero()});
  bridge->Trajectory(1, both);
  bridge->Step();
  EXPECT_EQ(bridge->state().vehicles[1].status, "p 1.0 2.0 3.0 v 0.00 -1.00 0.00");
  TrajectoryCommand thrust;  // an acceleration alone is flown, not a hold
  thrust.points.push_back({Vec3::Zero(), {}, Vec3::Zero(), Vec3(0, 0, 0.5)});
  bridge->Trajectory(1, thrust);
  bridge->Step();
  EXPECT_EQ(bridge->state().vehicles[1].status, "a 0.00 0.00 0.50");
  bridge->Trajectory(1, TrajectoryCommand{{{Vec3::Zero(), {}, Vec3::Zero(), Vec3::Zero()}}});
  bridge->Step();
  EXPECT_EQ(bridge->state().vehicles[1].status, "hold");
}

TEST(CaricBridge, ALossRecordsHowFreshItsNodesLastCommandWas) {
  auto bridge = TowersBridge(120.0);
  // The photographer is sent to a point on a tower's face (where the reference baseline sent one in
  // session 11), the command resent at 20 Hz: it flies into the tower.
  TrajectoryCommand into;
  into.points.push_back({Vec3(38.4, 60.3, 7.8), {}, Vec3::Zero(), Vec3::Zero()});
  for (int tick = 0; tick < 60 * 400 && bridge->Alive(1); ++tick) {
    if (tick % 20 == 0) bridge->Trajectory(1, into);
    bridge->Step();
  }
  ASSERT_FALSE(bridge->Alive(1));
  const CommandCounters& c = bridge->counters(1);
  ASSERT_TRUE(c.lost_at_s.has_value());
  ASSERT_TRUE(c.command_age_at_loss_s.has_value());
  EXPECT_LT(*c.command_age_at_loss_s, 0.05 + 1e-9);  // resent every 20 ticks (50 ms)
  EXPECT_EQ(c.command_at_loss, "p 38.4 60.3 7.8");
  const sim::MissionResult r = bridge->Result(1.0);
  ASSERT_EQ(r.collisions.size(), 1u);
  EXPECT_EQ(*c.lost_at_s, r.collisions[0].time_s);  // the clock and the tick of the result's collision
  // The explorer, never commanded, is alive and has no loss record.
  EXPECT_TRUE(bridge->Alive(0));
  EXPECT_FALSE(bridge->counters(0).lost_at_s.has_value());
}

TEST(CaricBridge, TheBoxVerticesAreEightPerBox) {
  auto spec = MakeBuiltinScenario("towers");
  auto scenario = Scenario::Build(*spec);
  ASSERT_TRUE(scenario.ok());
  const std::vector<Vec3> v = BoxVertices(**scenario);
  ASSERT_EQ(v.size(), 8 * (*scenario)->boxes().size());
  for (std::size_t b = 0; b < (*scenario)->boxes().size(); ++b) {
    const std::array<Vec3, 8> c = CaricCorners((*scenario)->boxes()[b]);
    for (std::size_t k = 0; k < 8; ++k) EXPECT_EQ(v[8 * b + k], c[k]);
  }
}

TEST(CaricBridge, BoxCornersComeInCaricsOrderWorkedByHand) {
  // Centre (10, 20, 5), size 4 x 2 x 6, yawed 90 degrees: the box's x axis is the world's +y, its y axis
  // the world's -x. Rz(90) takes (a, b, c) to (-b, a, c).
  OrientedBox box;
  box.center_m = Vec3(10, 20, 5);
  box.size_m = Vec3(4, 2, 6);
  box.R_world_box = RotationFromYawPitchRoll(kPi / 2, 0, 0);
  const std::array<Vec3, 8> c = CaricCorners(box);
  const Vec3 expected[8] = {{11, 18, 2}, {11, 22, 2}, {9, 22, 2}, {9, 18, 2},   // bottom, counter-clockwise
                            {11, 18, 8}, {11, 22, 8}, {9, 22, 8}, {9, 18, 8}};  // top, above them
  for (std::size_t k = 0; k < 8; ++k) EXPECT_NEAR((c[k] - expected[k]).norm(), 0.0, 1e-12) << "corner " << k;
  // What the reference baseline reads from them: the box's edges and faces.
  EXPECT_NEAR((c[1] - c[0]).norm(), 4.0, 1e-12);                                        // x size
  EXPECT_NEAR((c[3] - c[0]).norm(), 2.0, 1e-12);                                        // y size
  EXPECT_NEAR((c[4] - c[0]).norm(), 6.0, 1e-12);                                        // z size
  EXPECT_NEAR(((c[1] + c[2] + c[5] + c[6]) / 4 - Vec3(10, 22, 5)).norm(), 0.0, 1e-12);  // the +x face's centre
}

}  // namespace
}  // namespace si::bridge
