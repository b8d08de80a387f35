// Unit tests of the `caric` strategy's pieces on small inline inputs: the config (defaults, the
// reference preset, strict YAML), the GCS (an assignment from roster reports, repeated until
// acknowledged), the gimbal aiming and one explorer decision on a hand-made world.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "caric/caric_config.h"
#include "caric/caric_motion.h"
#include "caric/caric_protocol.h"
#include "caric/caric_vehicle_planner.h"
#include "caric/gcs_planner.h"

namespace si::caric {
namespace {

TEST(CaricConfig, DefaultsArePaperAndReferenceDiffers) {
  const CaricConfig paper;
  EXPECT_TRUE(paper.Validate().ok());
  EXPECT_EQ(paper.layer_stride, 3);
  EXPECT_EQ(paper.task_area.path_start, PathStart::kGcs);
  EXPECT_EQ(paper.yield_rule, YieldRule::kPriority);
  EXPECT_EQ(paper.region_split, RegionSplit::kStartDelay);
  EXPECT_TRUE(paper.fly_seen_free_only);
  const CaricConfig ref = CaricConfig::Reference();
  EXPECT_TRUE(ref.Validate().ok());
  EXPECT_EQ(ref.layer_stride, 4);
  EXPECT_EQ(ref.task_area.path_start, PathStart::kFirstExplorer);
  EXPECT_DOUBLE_EQ(ref.astar.face_step_cost, 10.0);
  EXPECT_DOUBLE_EQ(ref.astar.edge_step_cost, 14.0);
  EXPECT_DOUBLE_EQ(ref.astar.corner_step_cost, 17.0);
  EXPECT_EQ(ref.transfer_max_expansions, 1000);
  EXPECT_DOUBLE_EQ(ref.roster_timeout_s, 10.0);
  EXPECT_FALSE(ref.roster_complete_when_all_reported);
  EXPECT_DOUBLE_EQ(ref.cruise_speed_mps, 2.0);
  EXPECT_EQ(ref.layer_search.metric, search::LayerMetric::kUnitFace4);
  EXPECT_EQ(ref.entry_order.origin, search::EntryOrigin::kMinCorner);
  EXPECT_EQ(ref.region_split, RegionSplit::kEqual);
}

TEST(CaricConfig, YamlPresetAndOverrides) {
  const auto c = ParseCaricConfig("preset: reference\nlayer_stride: 2\nastar: {max_expansions: 77}\n", "t.yaml");
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->layer_stride, 2);
  EXPECT_EQ(c->astar.max_expansions, 77);
  EXPECT_DOUBLE_EQ(c->astar.face_step_cost, 10.0);  // from the preset
  const auto d =
      ParseCaricConfig("region_split: equal\nfly_seen_free_only: false\nlidar_silent_after_s: 2\n", "t.yaml");
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_EQ(d->region_split, RegionSplit::kEqual);
  EXPECT_FALSE(d->fly_seen_free_only);
  EXPECT_DOUBLE_EQ(d->lidar_silent_after_s, 2.0);
  EXPECT_FALSE(ParseCaricConfig("region_split: fair\n", "t.yaml").ok());
  EXPECT_FALSE(ParseCaricConfig("lidar_silent_after_s: 0\n", "t.yaml").ok());
}

TEST(CaricConfig, YamlIsStrict) {
  const auto unknown = ParseCaricConfig("layer_strid: 2\n", "t.yaml");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("layer_strid"), std::string::npos) << unknown.error().message;
  EXPECT_FALSE(ParseCaricConfig("layer_stride: 0\n", "t.yaml").ok());     // invalid value
  EXPECT_FALSE(ParseCaricConfig("layer_stride: 2.5\n", "t.yaml").ok());   // not an integer
  EXPECT_FALSE(ParseCaricConfig("yield_rule: polite\n", "t.yaml").ok());  // not a choice
  EXPECT_FALSE(ParseCaricConfig("astar: {colour: 3}\n", "t.yaml").ok());  // nested unknown key
}

OrientedBox Box(const Vec3& centre, const Vec3& size) {
  OrientedBox b;
  b.center_m = centre;
  b.size_m = size;
  b.R_world_box = Mat3::Identity();
  return b;
}

TEST(GcsPlanner, AssignsWhenEveryRosterEntryReportedAndRepeatsUntilAcknowledged) {
  const std::vector<sim::RosterEntry> roster = {
      {"gcs", sim::NodeRole::kGcs}, {"e1", sim::NodeRole::kExplorer}, {"p1", sim::NodeRole::kPhotographer}};
  const std::vector<OrientedBox> boxes = {Box(Vec3(20, 0, 10), Vec3(10, 10, 20)),
                                          Box(Vec3(40, 0, 10), Vec3(10, 10, 20))};
  GcsPlanner gcs{CaricConfig{}};
  sim::Observation obs;
  obs.name = "gcs";
  obs.role = sim::NodeRole::kGcs;
  obs.roster = &roster;
  obs.boxes = &boxes;
  obs.time_s = 0.1;
  obs.inbox = {sim::Message{"e1", "", msg::RosterReport{1, Vec3(0, 0, 0.1)}}};
  EXPECT_TRUE(gcs.Tick(obs).outbox.empty());  // p1 has not reported yet
  EXPECT_FALSE(gcs.assignment().has_value());
  obs.time_s = 0.2;
  obs.inbox = {sim::Message{"p1", "", msg::RosterReport{2, Vec3(1, 0, 0.1)}}};
  const sim::PlannerOutput out = gcs.Tick(obs);
  ASSERT_TRUE(gcs.assignment().has_value());
  ASSERT_EQ(out.outbox.size(), 1u);
  const auto* a = out.outbox[0].payload.As<TaskAssignment>();
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(a->areas.size(), 1u);
  EXPECT_EQ(a->areas[0].team.leader, "e1");
  EXPECT_EQ(a->areas[0].team.photographers, std::vector<std::string>{"p1"});
  EXPECT_EQ(a->areas[0].boxes.size(), 2u);
  // Repeated (after the period) until both acknowledged.
  obs.inbox.clear();
  obs.time_s = 1.0;
  EXPECT_EQ(gcs.Tick(obs).outbox.size(), 1u);
  obs.time_s = 2.0;
  obs.inbox = {sim::Message{"e1", "gcs", msg::StatusFlag{kFlagAssignmentAck, 0}},
               sim::Message{"p1", "gcs", msg::StatusFlag{kFlagAssignmentAck, 0}}};
  EXPECT_TRUE(gcs.Tick(obs).outbox.empty());
}

TEST(GcsPlanner, RosterTimeoutWithoutKnownRoster) {
  const std::vector<OrientedBox> boxes = {Box(Vec3(20, 0, 10), Vec3(10, 10, 20))};
  GcsPlanner gcs{CaricConfig::Reference()};
  sim::Observation obs;
  obs.boxes = &boxes;
  obs.time_s = 1.0;
  obs.inbox = {sim::Message{"e1", "", msg::RosterReport{1, Vec3(0, 0, 0.1)}}};
  (void)gcs.Tick(obs);
  obs.inbox.clear();
  obs.time_s = 10.9;
  (void)gcs.Tick(obs);
  EXPECT_FALSE(gcs.assignment().has_value());
  obs.time_s = 11.0;
  EXPECT_EQ(gcs.Tick(obs).outbox.size(), 1u);
}

TEST(CaricGimbal, AimAtClampsAndReportsReached) {
  const CaricConfig c;
  // Straight ahead and level.
  GimbalAim aim = AimAt(Vec3(0, 0, 10), Vec3(5, 0, 10), 0.0, c);
  EXPECT_NEAR(aim.world_yaw_rad, 0.0, 1e-12);
  EXPECT_NEAR(aim.pitch_rad, 0.0, 1e-12);
  // Below: positive pitch, clamped to 80 degrees straight down.
  aim = AimAt(Vec3(0, 0, 10), Vec3(0, 0, 5), 0.3, c);
  EXPECT_NEAR(aim.pitch_rad, c.gimbal_pitch_limit_rad, 1e-12);
  EXPECT_NEAR(aim.gimbal_yaw_rad, 0.0, 1e-12);
  // Behind: the gimbal yaw is clamped to +-90 degrees relative to the body.
  aim = AimAt(Vec3(0, 0, 0), Vec3(-5, 0.1, 0), 0.0, c);
  EXPECT_NEAR(aim.gimbal_yaw_rad, kPi / 2, 1e-12);
  sim::GimbalState g;
  g.yaw_rad = kPi / 2;
  EXPECT_FALSE(AimReached(aim, 0.0, g, c));     // the body must turn too
  EXPECT_TRUE(AimReached(aim, kPi / 2, g, c));  // body yaw + gimbal yaw = target yaw
}

// A hand-made world for one explorer e1 at (0, 0, 5): one 10 x 10 x 20 m box centred at (30, 0, 10).
struct OneExplorerWorld {
  std::vector<sim::RosterEntry> roster = {{"gcs", sim::NodeRole::kGcs}, {"e1", sim::NodeRole::kExplorer}};
  std::vector<OrientedBox> boxes = {Box(Vec3(30, 0, 10), Vec3(10, 10, 20))};
  CaricVehiclePlanner planner{CaricConfig{}, "e1", sim::NodeRole::kExplorer};
  sim::Observation obs;

  OneExplorerWorld() {
    obs.name = "e1";
    obs.roster = &roster;
    obs.boxes = &boxes;
    obs.state.position_m = Vec3(0, 0, 5);
  }
  // The GCS's assignment, delivered at time t.
  void DeliverAssignment(double t) {
    const std::vector<RosterVehicle> heard = {{"e1", Role::kExplorer, Vec3(0, 0, 5)}};
    obs.time_s = t;
    obs.inbox = {sim::Message{"gcs", "", MakeTaskAssignment(heard, boxes, Vec3(0, 0, 0), TaskAreaConfig{})}};
  }
};

// A split part keeps the flight axis of the box it was cut from, also where that is no longer its
// longest side: the vehicle's submap must be laid out along the axis the GCS sent. Here the part is
// 10 x 10 x 6 m flown bottom to top (axis z), while its own longest sides are x and y.
TEST(CaricExplorer, TheSubmapOfASplitPartFollowsTheSentAxisNotItsLongestSide) {
  OneExplorerWorld world;
  const OrientedBox part = Box(Vec3(30, 0, 3), Vec3(10, 10, 6));
  ASSERT_EQ(PrincipalAxisOf(part), BoxAxis::kX);
  TaskArea area;
  area.team = Team{"e1", {}};
  const FaceCentres faces = FaceCentresAlong(part, BoxAxis::kZ);
  area.boxes.push_back(TaskBox{part, 0, BoxAxis::kZ, faces.negative_m, faces.positive_m});
  TaskAssignment assignment;
  assignment.areas.push_back(area);
  world.obs.time_s = 1.0;
  world.obs.inbox = {sim::Message{"gcs", "", assignment}};
  (void)world.planner.Tick(world.obs);
  const map::MapSet* maps = world.planner.maps();
  ASSERT_NE(maps, nullptr);
  ASSERT_EQ(maps->MapCount(), 2u);
  const map::Submap& submap = maps->submap(1);
  const map::VoxelMapConfig& config = CaricConfig{}.map;
  EXPECT_EQ(submap.LayerCount(), map::SubmapGridFrame(part, 2, false, config).dims_voxels.z);
  EXPECT_NE(submap.LayerCount(), map::SubmapGridFrame(part, false, config).dims_voxels.z);
  EXPECT_NEAR((submap.entry_exit().entry_W_m - faces.negative_m).norm(), 0.0, 1e-9);
  EXPECT_NEAR((submap.entry_exit().exit_W_m - faces.positive_m).norm(), 0.0, 1e-9);
}

// One explorer on a hand-made world: after the assignment it transfers toward the box's entry voxel
// and, with one wall point sensed, plans around it within a tick.
TEST(CaricExplorer, TransfersToTheFirstBoxAfterTheAssignment) {
  OneExplorerWorld world;
  CaricVehiclePlanner& planner = world.planner;
  sim::Observation& obs = world.obs;
  sim::PlannerOutput out = planner.Tick(obs);
  bool reported = false;
  for (const auto& m : out.outbox) reported = reported || m.payload.Is<msg::RosterReport>();
  EXPECT_TRUE(reported);
  EXPECT_EQ(planner.phase(), CaricVehiclePlanner::Phase::kWaitAssignment);

  world.DeliverAssignment(0.1);
  out = planner.Tick(obs);
  EXPECT_EQ(planner.phase(), CaricVehiclePlanner::Phase::kTransfer);
  bool acknowledged = false;
  for (const auto& m : out.outbox) {
    if (const auto* f = m.payload.As<msg::StatusFlag>()) acknowledged = acknowledged || f->code == kFlagAssignmentAck;
  }
  EXPECT_TRUE(acknowledged);
  // A wall point between the explorer and the box is mapped; the next command still heads for the box
  // (a velocity toward +x), and never sets a target inside the wall's voxel.
  obs.inbox.clear();
  obs.time_s = 0.6;
  sim::LidarScan scan;
  scan.origin_W_m = obs.state.position_m;
  scan.points_W_m = {Vec3(10.1, 0.1, 5.1)};
  obs.scans = {scan};
  out = planner.Tick(obs);
  // The point (and, with the 0.5 m hit margin, the voxels it lies within 0.5 m of) may block the
  // path: the explorer then holds for this tick and replans at the next one.
  obs.scans.clear();
  obs.time_s = 0.7;
  out = planner.Tick(obs);
  ASSERT_TRUE(out.setpoint.has_value());
  const Vec3 v = out.setpoint->velocity_mps;
  const Vec3 p = out.setpoint->position_m;
  const Vec3 heading = p.norm() > 0.01 ? Vec3(p - obs.state.position_m) : v;
  EXPECT_GT(heading.x(), 0.0);
  ASSERT_NE(planner.maps(), nullptr);
  EXPECT_TRUE(planner.maps()->global().IsOccupied(planner.maps()->global().IndexOf(Vec3(10.1, 0.1, 5.1))));
}

// With no lidar scan for longer than lidar_silent_after_s the explorer is blind: it drops its flight
// across the global map (nothing there is known free) and holds where it is; once scans arrive again it
// heads for the box.
TEST(CaricExplorer, ABlindExplorerHoldsUntilItsLidarIsBack) {
  OneExplorerWorld world;
  CaricVehiclePlanner& planner = world.planner;
  sim::Observation& obs = world.obs;
  static_cast<void>(planner.Tick(obs));
  world.DeliverAssignment(0.1);
  static_cast<void>(planner.Tick(obs));
  ASSERT_EQ(planner.phase(), CaricVehiclePlanner::Phase::kTransfer);
  obs.inbox.clear();
  sim::LidarScan scan;
  scan.origin_W_m = obs.state.position_m;
  const auto heading_x = [&](const sim::PlannerOutput& out) {
    EXPECT_TRUE(out.setpoint.has_value());
    if (!out.setpoint) return 0.0;
    // A velocity command, or a position setpoint (zero velocity).
    const Vec3& v = out.setpoint->velocity_mps;
    return v.norm() > 1e-9 ? v.x() : out.setpoint->position_m.x() - obs.state.position_m.x();
  };
  // Seeing: it flies toward the box (+x).
  obs.time_s = 0.5;
  obs.scans = {scan};
  EXPECT_GT(heading_x(planner.Tick(obs)), 0.5);
  // Silent for 1.5 s (> 1 s): it holds, for as long as the silence lasts.
  obs.scans.clear();
  for (const double t : {2.0, 2.5, 5.0, 9.0}) {
    obs.time_s = t;
    EXPECT_NEAR(heading_x(planner.Tick(obs)), 0.0, 1e-9) << "t = " << t;
  }
  // Scans again: it replans and moves on toward the box.
  obs.time_s = 9.1;
  obs.scans = {scan};
  static_cast<void>(planner.Tick(obs));
  obs.time_s = 9.6;
  EXPECT_GT(heading_x(planner.Tick(obs)), 0.5);
}

// A follower applies its explorer's map update whole and acknowledges it with its end; an update with a
// section for a submap it does not have (its task area came later than the explorer's) is applied
// where it can be but not acknowledged, so that the explorer sends those voxels again.
TEST(CaricPhotographer, AcknowledgesOnlyWholeMapUpdates) {
  const std::vector<sim::RosterEntry> roster = {
      {"gcs", sim::NodeRole::kGcs}, {"e1", sim::NodeRole::kExplorer}, {"p1", sim::NodeRole::kPhotographer}};
  const std::vector<OrientedBox> boxes = {Box(Vec3(30, 0, 10), Vec3(10, 10, 20))};
  CaricVehiclePlanner planner{CaricConfig{}, "p1", sim::NodeRole::kPhotographer};
  sim::Observation obs;
  obs.name = "p1";
  obs.role = sim::NodeRole::kPhotographer;
  obs.roster = &roster;
  obs.boxes = &boxes;
  obs.state.position_m = Vec3(2, 0, 5);
  static_cast<void>(planner.Tick(obs));
  const std::vector<RosterVehicle> heard = {{"e1", Role::kExplorer, Vec3(0, 0, 5)},
                                            {"p1", Role::kPhotographer, Vec3(2, 0, 5)}};
  obs.time_s = 0.1;
  obs.inbox = {sim::Message{"gcs", "", MakeTaskAssignment(heard, boxes, Vec3(0, 0, 0), TaskAreaConfig{})}};
  static_cast<void>(planner.Tick(obs));
  ASSERT_NE(planner.maps(), nullptr);
  ASSERT_EQ(planner.maps()->MapCount(), 2u);  // the global map and the box's submap

  const auto acknowledged = [](const sim::PlannerOutput& out) -> std::optional<std::uint32_t> {
    for (const auto& m : out.outbox) {
      if (const auto* a = m.payload.As<map::MapUpdateAck>()) return a->through_entry;
    }
    return std::nullopt;
  };
  map::MapUpdate update;
  update.begin_entry = 0;
  update.end_entry = 2;
  update.sections = {{map::kGlobalMapId, map::VoxelEvent::kOccupied, {{90, 80, 4}}},
                     {7, map::VoxelEvent::kOccupied, {{1, 1, 1}}}};  // no submap 7 here
  obs.time_s = 1.0;
  obs.inbox = {sim::Message{"e1", "p1", update}};
  EXPECT_FALSE(acknowledged(planner.Tick(obs)).has_value());
  EXPECT_TRUE(planner.maps()->global().IsOccupied({90, 80, 4}));  // the part it could apply

  update.sections.pop_back();
  obs.time_s = 2.0;
  obs.inbox = {sim::Message{"e1", "p1", update}};
  const std::optional<std::uint32_t> ack = acknowledged(planner.Tick(obs));
  ASSERT_TRUE(ack.has_value());
  EXPECT_EQ(*ack, 2u);
}

}  // namespace
}  // namespace si::caric
