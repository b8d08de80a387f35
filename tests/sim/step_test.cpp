// sim::Step on a tiny model, one tick at a time: what each part of a tick does to the state.

#include "sim/step.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/model.h"
#include "sim/state.h"
#include "sim/test_worlds.h"

namespace si::sim {
namespace {

struct Ping {
  static constexpr const char* kTypeName = "step_test.ping";
  int value = 0;
  [[nodiscard]] std::size_t EncodedSizeBytes() const { return 4; }
};

struct Other {
  static constexpr const char* kTypeName = "step_test.other";
  [[nodiscard]] std::size_t EncodedSizeBytes() const { return 1; }
};

class StepTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto scenario = Scenario::Build(testing::WallSpec());
    ASSERT_TRUE(scenario.ok()) << scenario.error().message;
    scenario_ = *scenario;
    model_ = Make(MissionConfig{});
  }

  std::shared_ptr<const Model> Make(const MissionConfig& config) {
    auto model = MakeModel(*scenario_, config);
    EXPECT_TRUE(model.ok()) << model.error().message;
    return model.ok() ? *model : nullptr;
  }

  // Inputs where only vehicle i (0-based) decided something.
  Inputs For(std::size_t vehicle, NodeInput input) const {
    Inputs inputs;
    inputs.nodes.resize(model_->roster.size());
    inputs.nodes[vehicle + 1] = std::move(input);
    return inputs;
  }

  static NodeInput Climb(double z_m) {
    NodeInput in;
    Setpoint s;
    s.position_m = Vec3(0, 0, z_m);
    in.setpoint = s;
    return in;
  }

  std::shared_ptr<const Scenario> scenario_;
  std::shared_ptr<const Model> model_;
};

TEST_F(StepTest, ModelOrdersTheRosterGcsThenExplorersThenPhotographers) {
  ASSERT_EQ(model_->roster.size(), 3u);
  EXPECT_EQ(model_->roster[0].role, NodeRole::kGcs);
  EXPECT_EQ(model_->roster[1].name, "jurong");
  EXPECT_EQ(model_->roster[2].name, "changi");
  EXPECT_EQ(model_->limit_ticks, 20 * kTicksPerSecond);  // the scenario's limit
}

TEST_F(StepTest, MakeModelRejectsBadConfigurations) {
  MissionConfig negative;
  negative.time_limit_s = -1.0;
  EXPECT_FALSE(MakeModel(*scenario_, negative).ok());
  MissionConfig unknown;
  unknown.faults.kills.push_back(VehicleKill{"nobody", 1.0});
  auto model = MakeModel(*scenario_, unknown);
  ASSERT_FALSE(model.ok());
  EXPECT_NE(model.error().message.find("nobody"), std::string::npos);

  ScenarioSpec inside = testing::WallSpec();
  inside.vehicles[0].position_m = Vec3(10.5, 0, 5);  // in the wall, the body crossing its faces
  auto bad = Scenario::Build(inside);
  ASSERT_TRUE(bad.ok());
  auto spawn = MakeModel(**bad, MissionConfig{});
  ASSERT_FALSE(spawn.ok());
  EXPECT_NE(spawn.error().message.find("jurong"), std::string::npos);
}

TEST_F(StepTest, ModelsOfOneScenarioCanShareTheRayCaster) {
  auto other = MakeModel(*scenario_, MissionConfig{}, model_->caster);
  ASSERT_TRUE(other.ok());
  EXPECT_EQ((*other)->caster.get(), model_->caster.get());
}

TEST_F(StepTest, InitialStateRestsAtTheSpawnsWithNothingScored) {
  const State state = MakeInitialState(*model_);
  EXPECT_EQ(state.tick, 0);
  EXPECT_FALSE(state.started());
  ASSERT_EQ(state.vehicles.size(), 2u);
  EXPECT_EQ(state.vehicles[1].body.position_m, Vec3(0, 3, 0.1));
  EXPECT_TRUE(state.vehicles[0].alive);
  EXPECT_EQ(state.board.GcsScore(), 0.0);
  EXPECT_EQ(state.mailboxes.size(), 3u);
}

TEST_F(StepTest, WithoutCommandsAVehicleStaysOnTheGroundAndTheTickAdvances) {
  State state = MakeInitialState(*model_);
  for (int k = 0; k < 100; ++k) Step(*model_, state, Inputs{});
  EXPECT_EQ(state.tick, 100);
  EXPECT_NEAR(state.vehicles[0].body.position_m.z(), 0.1, 1e-9);
  EXPECT_FALSE(state.started());
}

TEST_F(StepTest, ASetpointIsTakenAtItsTickAndTheVehicleClimbsAndStartsTheClock) {
  State state = MakeInitialState(*model_);
  Step(*model_, state, For(0, Climb(3.0)));
  ASSERT_TRUE(state.vehicles[0].setpoint.has_value());
  EXPECT_EQ(state.vehicles[0].setpoint_tick, 0);
  // The command times out after 0.1 s (40 ticks) without a new one: send it every 40 ticks.
  for (int k = 1; k < 400; ++k) Step(*model_, state, k % 40 == 0 ? For(0, Climb(3.0)) : Inputs{});
  EXPECT_GT(state.vehicles[0].body.position_m.z(), 1.0);
  EXPECT_TRUE(state.started());
  EXPECT_GT(state.vehicles[0].result.distance_m, 0.9);
  EXPECT_NEAR(state.vehicles[1].body.position_m.z(), 0.1, 1e-9);  // changi had no command
}

TEST_F(StepTest, NonFiniteCommandsAreRejectedAndCounted) {
  State state = MakeInitialState(*model_);
  NodeInput in = Climb(std::numeric_limits<double>::quiet_NaN());
  in.gimbal = GimbalCommand{GimbalCommand::Mode::kAngle, std::numeric_limits<double>::infinity(), 0.0};
  Step(*model_, state, For(0, in));
  EXPECT_FALSE(state.vehicles[0].setpoint.has_value());
  EXPECT_EQ(state.vehicles[0].result.rejected_setpoints, 2u);
}

TEST_F(StepTest, AMessageReachesEveryLinkedNodesMailboxInOneTickAndItsBytesAreCounted) {
  State state = MakeInitialState(*model_);
  NodeInput in;
  in.outbox.push_back(Message{"", kBroadcast, Ping{7}});
  Step(*model_, state, For(0, in));
  // Header: 2 + "jurong" (6) + 2 + "" (0) + 1 type byte, then the 4-byte payload.
  EXPECT_EQ(state.comm_bytes, 15u);
  EXPECT_EQ(state.vehicles[0].result.comm_bytes_sent, 15u);
  EXPECT_EQ(state.vehicles[0].result.messages_sent, 1u);
  for (const std::size_t node : {0u, 2u}) {
    ASSERT_EQ(state.mailboxes[node].inbox.size(), 1u) << node;
    const Message& m = state.mailboxes[node].inbox[0];
    EXPECT_EQ(m.from, "jurong");
    const Ping* ping = m.payload.As<Ping>();
    ASSERT_TRUE(ping != nullptr);
    EXPECT_EQ(ping != nullptr ? ping->value : -1, 7);
    EXPECT_EQ(m.payload.As<Other>(), nullptr);
    EXPECT_STREQ(m.payload.type_name(), "step_test.ping");
  }
  EXPECT_TRUE(state.mailboxes[1].inbox.empty());  // not to the sender itself
}

TEST_F(StepTest, AMessageToOneNodeReachesOnlyItAndNeverADeadOne) {
  State state = MakeInitialState(*model_);
  NodeInput in;
  in.outbox.push_back(Message{"", "changi", Ping{1}});
  Step(*model_, state, For(0, in));
  EXPECT_TRUE(state.mailboxes[0].inbox.empty());
  EXPECT_EQ(state.mailboxes[2].inbox.size(), 1u);

  state.vehicles[1].alive = false;
  state.mailboxes[2].inbox.clear();
  NodeInput again;
  again.outbox.push_back(Message{"", "changi", Ping{2}});
  Step(*model_, state, For(0, again));
  EXPECT_TRUE(state.mailboxes[2].inbox.empty());
  EXPECT_EQ(state.comm_bytes, 2 * (2u + 6 + 2 + 6 + 1 + 4));  // still counted for the sender
}

TEST_F(StepTest, OnlyExplorersScanAtLidarTicks) {
  State state = MakeInitialState(*model_);
  Step(*model_, state, Inputs{});  // tick 0 is a lidar tick
  ASSERT_EQ(state.scanned.size(), 1u);
  EXPECT_EQ(state.scanned[0], 0u);
  ASSERT_EQ(state.mailboxes[1].scans.size(), 1u);
  EXPECT_FALSE(state.mailboxes[1].scans[0].points_W_m.empty());  // the ground and the wall
  EXPECT_TRUE(state.mailboxes[2].scans.empty());
  Step(*model_, state, Inputs{});  // tick 1 is not
  EXPECT_TRUE(state.scanned.empty());
  EXPECT_EQ(state.mailboxes[1].scans.size(), 1u);
  EXPECT_GT(state.profile.lidar_rays, 0u);
}

TEST_F(StepTest, AForkedStateStepsExactlyLikeTheOriginal) {
  State state = MakeInitialState(*model_);
  for (int k = 0; k < 200; ++k) Step(*model_, state, k % 40 == 0 ? For(0, Climb(4.0)) : Inputs{});
  State fork = state;
  for (int k = 200; k < 600; ++k) {
    Step(*model_, state, k % 40 == 0 ? For(0, Climb(6.0)) : Inputs{});
    Step(*model_, fork, k % 40 == 0 ? For(0, Climb(6.0)) : Inputs{});
  }
  EXPECT_EQ(state.vehicles[0].body.position_m, fork.vehicles[0].body.position_m);
  EXPECT_EQ(state.vehicles[0].body.velocity_mps, fork.vehicles[0].body.velocity_mps);
  EXPECT_EQ(state.board.GcsScore(), fork.board.GcsScore());
  EXPECT_EQ(state.tick, fork.tick);
}

TEST_F(StepTest, APlannerFailureStopsTheCommandsAndIsReported) {
  State state = MakeInitialState(*model_);
  Step(*model_, state, For(0, Climb(3.0)));
  NodeInput failed;
  failed.failure = "boom";
  Step(*model_, state, For(0, failed));
  EXPECT_FALSE(state.vehicles[0].setpoint.has_value());
  EXPECT_EQ(state.vehicles[0].result.planner_error, "boom");
  ASSERT_EQ(state.planner_errors.size(), 1u);
  EXPECT_EQ(state.planner_errors[0].node, "jurong");
  EXPECT_EQ(state.planner_errors[0].what, "boom");
}

TEST_F(StepTest, AScheduledKillTakesEffectAtItsMissionTime) {
  MissionConfig config;
  config.faults.kills.push_back(VehicleKill{"changi", 0.5});
  model_ = Make(config);
  State state = MakeInitialState(*model_);
  // jurong takes off and starts the clock; changi is killed 0.5 s (200 ticks) later.
  Tick started_at = -1;
  for (int k = 0; k < 800; ++k) {
    Step(*model_, state, k % 40 == 0 ? For(0, Climb(3.0)) : Inputs{});
    if (started_at < 0 && state.started()) started_at = state.start_tick;
    if (started_at >= 0 && state.tick - 1 == started_at + 199) {
      EXPECT_TRUE(state.vehicles[1].alive);
    }
  }
  ASSERT_GE(started_at, 0);
  EXPECT_FALSE(state.vehicles[1].alive);
  EXPECT_TRUE(state.vehicles[1].result.killed_by_fault);
  ASSERT_EQ(state.faults.size(), 1u);
  EXPECT_DOUBLE_EQ(state.faults[0].time_s, 0.5);
}

TEST_F(StepTest, ACollisionWithTheStructureKillsTheVehicle) {
  State state = MakeInitialState(*model_);
  state.vehicles[0].body.position_m = Vec3(9.5, 0, 5);  // body radius 0.63: touches the wall at x = 10
  Step(*model_, state, Inputs{});
  EXPECT_FALSE(state.vehicles[0].alive);
  ASSERT_EQ(state.collisions.size(), 1u);
  EXPECT_EQ(state.collisions[0].vehicle, "jurong");
  EXPECT_EQ(state.collisions[0].other, "structure");
}

// Near misses are taken from the true positions at capture ticks once the clock runs: the structure's
// distance (without the ground) and the closest pair.
TEST_F(StepTest, NearMissesAreTheClosestApproachesToTheStructureAndBetweenVehicles) {
  State state = MakeInitialState(*model_);
  state.start_tick = 0;
  for (int k = 0; k < 81; ++k) {
    state.vehicles[0].body.position_m = Vec3(7.5, 0.0, 1.5);  // the wall's face 2.5 m away, the ground 1.5 m
    state.vehicles[1].body.position_m = Vec3(7.5, k < 40 ? 4.0 : 2.0, 1.5);
    state.vehicles[0].body.velocity_mps = Vec3::Zero();
    state.vehicles[1].body.velocity_mps = Vec3::Zero();
    Step(*model_, state, Inputs{});
  }
  // (Within one 2.5 ms physics step of the positions set.)
  EXPECT_NEAR(state.vehicles[0].result.min_structure_distance_m, 2.5, 1e-3);
  EXPECT_NEAR(state.vehicles[1].result.min_structure_distance_m, 2.5, 1e-3);
  EXPECT_NEAR(state.min_separation_m, 2.0, 1e-3);  // ticks 40 and 80 saw them 2 m apart
  // Far from everything: the range itself.
  State far = MakeInitialState(*model_);
  far.start_tick = 0;
  far.vehicles[0].body.position_m = Vec3(-20.0, 0.0, 20.0);
  Step(*model_, far, Inputs{});
  EXPECT_DOUBLE_EQ(far.vehicles[0].result.min_structure_distance_m, kNearMissRange_m);
}

// The clearance ball that lets most ticks skip the exact body test must never skip a touch: a body
// moved toward the wall 1 cm a tick lives exactly as long as the exact test finds it clear.
TEST_F(StepTest, TheCollisionSkipNeverMissesATouch) {
  State state = MakeInitialState(*model_);
  int ticks = 0;
  for (int k = 0; k < 400 && state.vehicles[0].alive; ++k, ++ticks) {
    state.vehicles[0].body.position_m = Vec3(7.0 + 0.01 * k, 0.0, 5.0);
    state.vehicles[0].body.velocity_mps = Vec3::Zero();
    Step(*model_, state, Inputs{});
    // Where the step left the body, the exact test decides; the state must agree with it.
    const bool touches = model_->caster->Overlaps(BodyOf(*model_, state, 0));
    EXPECT_EQ(state.vehicles[0].alive, !touches) << "tick " << k;
  }
  EXPECT_FALSE(state.vehicles[0].alive);
  EXPECT_GT(ticks, 200);  // it flew ~2.4 m, skipping most exact tests, before touching at x = 10 - r
}

}  // namespace
}  // namespace si::sim
