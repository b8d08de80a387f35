// Issue 25: no vehicle may stay at its spawn all mission. The take-off protocol (caric_takeoff.h), the
// GCS adding a vehicle heard late (gcs_planner.h), and the relays (caric_relay.h).

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "caric/caric_config.h"
#include "caric/caric_protocol.h"
#include "caric/caric_takeoff.h"
#include "caric/caric_vehicle_planner.h"
#include "caric/gcs_planner.h"

namespace si::caric {
namespace {

OrientedBox Box(const Vec3& centre, const Vec3& size) {
  OrientedBox b;
  b.center_m = centre;
  b.size_m = size;
  b.R_world_box = Mat3::Identity();
  return b;
}

std::optional<TaskAssignment> AssignmentIn(const sim::PlannerOutput& out) {
  for (const sim::Message& m : out.outbox) {
    if (const auto* a = m.payload.As<TaskAssignment>()) return *a;
  }
  return std::nullopt;
}

TEST(CaricLate, APhotographerGoesToTheTeamWithTheFewestPhotographersPerVolume) {
  TaskAssignment a;
  TaskArea big{Team{"e1", {"p1"}}, {}};
  big.boxes.push_back(TaskBox{Box(Vec3(0, 0, 10), Vec3(10, 10, 40)), 0, BoxAxis::kZ, Vec3::Zero(), Vec3::Zero()});
  TaskArea small{Team{"e2", {"p2"}}, {}};
  small.boxes.push_back(TaskBox{Box(Vec3(50, 0, 10), Vec3(10, 10, 20)), 1, BoxAxis::kZ, Vec3::Zero(), Vec3::Zero()});
  TaskArea none{Team{"e3", {}}, {}};  // no boxes: not a candidate
  a.areas = {small, big, none};
  ASSERT_TRUE(AddLateVehicle(a, "p3", Role::kPhotographer));
  EXPECT_EQ(a.revision, 1u);
  EXPECT_EQ(a.areas[1].team.photographers, (std::vector<std::string>{"p1", "p3"}));  // 1 per 4000 m3 < 1 per 2000
  EXPECT_FALSE(AddLateVehicle(a, "p3", Role::kPhotographer));                        // already named
  EXPECT_EQ(a.revision, 1u);
  ASSERT_TRUE(AddLateVehicle(a, "e4", Role::kExplorer));
  EXPECT_EQ(a.areas.back().team.leader, "e4");
  EXPECT_TRUE(a.areas.back().boxes.empty());
}

// The GCS formed its teams without p2 (roster timeout); p2's report, relayed by e1, gets p2 a team in
// the next revision, which goes out until every vehicle acknowledged it.
TEST(CaricLate, TheGcsAddsALatePhotographerReportToATeam) {
  const std::vector<sim::RosterEntry> roster = {{"gcs", sim::NodeRole::kGcs},
                                                {"e1", sim::NodeRole::kExplorer},
                                                {"p1", sim::NodeRole::kPhotographer},
                                                {"p2", sim::NodeRole::kPhotographer}};
  const std::vector<OrientedBox> boxes = {Box(Vec3(20, 0, 10), Vec3(10, 10, 20))};
  GcsPlanner gcs{CaricConfig{}};
  sim::Observation obs;
  obs.roster = &roster;
  obs.boxes = &boxes;
  obs.time_s = 0.1;
  obs.inbox = {sim::Message{"e1", "", msg::RosterReport{1, Vec3(0, 0, 0.1)}},
               sim::Message{"p1", "", msg::RosterReport{2, Vec3(1.4, 0, 0.1)}}};
  (void)gcs.Tick(obs);
  obs.inbox.clear();
  obs.time_s = 10.2;
  const std::optional<TaskAssignment> first = AssignmentIn(gcs.Tick(obs));
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->revision, 0u);
  ASSERT_EQ(first->areas.size(), 1u);
  EXPECT_EQ(first->areas.front().team.photographers, std::vector<std::string>{"p1"});
  obs.time_s = 20.0;
  obs.inbox = {sim::Message{"e1", "gcs", msg::RosterRelay{"p2", msg::RosterReport{2, Vec3(2.8, 0, 0.1)}}}};
  const std::optional<TaskAssignment> second = AssignmentIn(gcs.Tick(obs));
  ASSERT_TRUE(second.has_value());
  EXPECT_EQ(second->revision, 1u);
  ASSERT_EQ(second->areas.size(), 1u);
  EXPECT_EQ(second->areas.front().team.photographers, (std::vector<std::string>{"p1", "p2"}));
  // Acknowledging revision 0 is not enough; revision 1 from everyone ends the broadcasts.
  obs.time_s = 21.0;
  obs.inbox = {sim::Message{"e1", "gcs", msg::StatusFlag{kFlagAssignmentAck, 0}},
               sim::Message{"p1", "gcs", msg::StatusFlag{kFlagAssignmentAck, 1}},
               sim::Message{"p2", "gcs", msg::StatusFlag{kFlagAssignmentAck, 1}}};
  EXPECT_TRUE(AssignmentIn(gcs.Tick(obs)).has_value());
  obs.time_s = 22.0;
  obs.inbox = {sim::Message{"e1", "gcs", msg::StatusFlag{kFlagAssignmentAck, 1}}};
  EXPECT_FALSE(AssignmentIn(gcs.Tick(obs)).has_value());
}

// e1 at its spawn 1.4 m from p1's: p1 (assigned to e1) stays on the ground while e1 is on the ground
// beside it, while e1 hovers in its column, and while e1 is within the follow distance; it climbs its
// column once e1 has gone.
struct PhotographerBesideItsExplorer {
  std::vector<sim::RosterEntry> roster = {
      {"gcs", sim::NodeRole::kGcs}, {"e1", sim::NodeRole::kExplorer}, {"p1", sim::NodeRole::kPhotographer}};
  std::vector<OrientedBox> boxes = {Box(Vec3(40, 0, 10), Vec3(10, 10, 20))};
  CaricVehiclePlanner planner{CaricConfig{}, "p1", sim::NodeRole::kPhotographer};
  sim::Observation obs;

  PhotographerBesideItsExplorer() {
    obs.name = "p1";
    obs.role = sim::NodeRole::kPhotographer;
    obs.roster = &roster;
    obs.boxes = &boxes;
    obs.state.position_m = Vec3(1.4, 0, 0.1);
    (void)planner.Tick(obs);
    const std::vector<RosterVehicle> heard = {{"e1", Role::kExplorer, Vec3(0, 0, 0.1)},
                                              {"p1", Role::kPhotographer, Vec3(1.4, 0, 0.1)}};
    obs.time_s = 0.1;
    obs.inbox = {sim::Message{"gcs", "", MakeTaskAssignment(heard, boxes, Vec3(0, 0, 0), TaskAreaConfig{})}};
    (void)planner.Tick(obs);
  }
  // e1 heard at `position` at time t; the setpoint's height.
  double TickWithLeaderAt(double t, const Vec3& position) {
    obs.time_s = t;
    msg::PositionReport report;
    report.position_m = position;
    obs.inbox = {sim::Message{"e1", "", report}};
    const sim::PlannerOutput out = planner.Tick(obs);
    EXPECT_TRUE(out.setpoint.has_value());
    return out.setpoint ? out.setpoint->position_m.z() : -1.0;
  }
};

TEST(CaricTakeoff, APhotographerDoesNotLiftWhileItsLeaderIsWithinContactDistance) {
  PhotographerBesideItsExplorer world;
  ASSERT_EQ(world.planner.phase(), CaricPhase::kTransfer);
  EXPECT_LE(world.TickWithLeaderAt(0.2, Vec3(0, 0, 0.1)), 0.1);  // e1 ranks higher: it lifts first
  EXPECT_EQ(world.planner.state().takeoff.stage, TakeoffStage::kGround);
  EXPECT_LE(world.TickWithLeaderAt(2.0, Vec3(0, 0, 2.0)), 0.1);           // e1 climbing in the column
  EXPECT_LE(world.TickWithLeaderAt(4.0, Vec3(0, 0, 3.1)), 0.1);           // hovering there
  EXPECT_LE(world.TickWithLeaderAt(6.0, Vec3(5, 0, 3.1)), 0.1);           // within the follow distance
  EXPECT_NEAR(world.TickWithLeaderAt(8.0, Vec3(12, 0, 3.1)), 3.1, 1e-9);  // gone: climb the column
  EXPECT_EQ(world.planner.state().takeoff.stage, TakeoffStage::kClimb);
}

TEST(CaricTakeoff, TheWaitForTheLeaderEndsAfterItsBound) {
  PhotographerBesideItsExplorer world;
  const double bound_s = CaricConfig{}.takeoff_wait_max_s;
  // e1 hovers 4 m away (outside the column, within the follow distance) all the time.
  EXPECT_LE(world.TickWithLeaderAt(1.0, Vec3(-2.6, 0, 3.1)), 0.1);
  EXPECT_LE(world.TickWithLeaderAt(bound_s - 1.0, Vec3(-2.6, 0, 3.1)), 0.1);
  EXPECT_NEAR(world.TickWithLeaderAt(bound_s + 1.0, Vec3(-2.6, 0, 3.1)), 3.1, 1e-9);
}

TEST(CaricTakeoff, AfterTheBoundTheClimbStopsBelowAVehicleInTheColumn) {
  PhotographerBesideItsExplorer world;
  const double bound_s = CaricConfig{}.takeoff_wait_max_s;
  // 1.4 m away (no contact on the way up): after the bound it no longer counts.
  EXPECT_NEAR(PhotographerBesideItsExplorer{}.TickWithLeaderAt(bound_s + 1.0, Vec3(0, 0, 2.5)), 3.1, 1e-9);
  // e1 hovering where the bodies would touch on the way up (1.0 m from p1's axis, as on mbs).
  EXPECT_LE(world.TickWithLeaderAt(bound_s + 1.0, Vec3(0.4, 0, 1.5)), 0.1);  // too low to climb under
  EXPECT_NEAR(world.TickWithLeaderAt(bound_s + 2.0, Vec3(0.4, 0, 3.1)), 2.1, 1e-9);
}

// The explorer forwards the report of a photographer it does not know to the GCS; the next revision
// names it, and the explorer, still on its way to its first box, takes it on at once.
TEST(CaricLate, TheExplorerRelaysALateReportAndTakesTheMemberOn) {
  const std::vector<sim::RosterEntry> roster = {
      {"gcs", sim::NodeRole::kGcs}, {"e1", sim::NodeRole::kExplorer}, {"p2", sim::NodeRole::kPhotographer}};
  const std::vector<OrientedBox> boxes = {Box(Vec3(30, 0, 10), Vec3(10, 10, 20))};
  CaricVehiclePlanner planner{CaricConfig{}, "e1", sim::NodeRole::kExplorer};
  sim::Observation obs;
  obs.name = "e1";
  obs.roster = &roster;
  obs.boxes = &boxes;
  obs.state.position_m = Vec3(0, 0, 0.1);
  (void)planner.Tick(obs);
  TaskAssignment a =
      MakeTaskAssignment({{"e1", Role::kExplorer, Vec3(0, 0, 0.1)}}, boxes, Vec3(0, 0, 0), TaskAreaConfig{});
  obs.time_s = 0.1;
  obs.inbox = {sim::Message{"gcs", "", a}};
  (void)planner.Tick(obs);
  ASSERT_TRUE(planner.state().team.has_value());
  obs.time_s = 0.2;
  obs.inbox = {sim::Message{"p2", "", msg::RosterReport{2, Vec3(5, 0, 0.1)}}};
  bool relayed = false;
  for (const sim::Message& m : planner.Tick(obs).outbox) {
    if (const auto* r = m.payload.As<msg::RosterRelay>()) relayed = relayed || (r->name == "p2" && m.to == "gcs");
  }
  EXPECT_TRUE(relayed);
  ASSERT_TRUE(AddLateVehicle(a, "p2", Role::kPhotographer));
  obs.time_s = 0.3;
  obs.inbox = {sim::Message{"gcs", "", a}};
  (void)planner.Tick(obs);
  ASSERT_EQ(planner.phase(), CaricPhase::kTransfer);
  EXPECT_EQ(planner.state().team->team.photographers, std::vector<std::string>{"p2"});
  EXPECT_EQ(planner.state().Followers(), std::vector<std::string>{"p2"});
  EXPECT_FALSE(planner.state().next_team.has_value());
}

TEST(CaricLate, TheNewParametersAreReadAndValidated) {
  const auto c = ParseCaricConfig("preset: reference\ntakeoff_clearance_m: 3\nrelay_period_s: 2\n", "t.yaml");
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_DOUBLE_EQ(c->takeoff_clearance_m, 3.0);
  EXPECT_DOUBLE_EQ(c->relay_period_s, 2.0);
  EXPECT_DOUBLE_EQ(CaricConfig::Reference().takeoff_wait_max_s, CaricConfig{}.takeoff_wait_max_s);  // both rows
  EXPECT_FALSE(ParseCaricConfig("takeoff_wait_max_s: 0\n", "t.yaml").ok());
  EXPECT_FALSE(ParseCaricConfig("transfer_stall_s: -1\n", "t.yaml").ok());
}

}  // namespace
}  // namespace si::caric
