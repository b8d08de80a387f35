// The comparison of two run folders on runs made by hand (apps/cli/run_comparison.h): two boxes, four
// interest points, vehicles matched by name, each number worked out below from the frames.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "compare_tables.h"
#include "compare_text.h"
#include "run_comparison.h"
#include "run_facts.h"

namespace si::cli {
namespace {

sim::Replay HandReplay() {
  sim::Replay replay;
  // Box 1 spans x in [-5, 5], box 2 x in [15, 25]; both y in [-5, 5], z in [0, 10].
  OrientedBox box;
  box.center_m = Vec3(0, 0, 5);
  box.size_m = Vec3(10, 10, 10);
  replay.boxes.push_back(box);
  box.center_m = Vec3(20, 0, 5);
  replay.boxes.push_back(box);
  // Points 0 and 1 in box 1, point 2 in box 2, point 3 in none.
  for (const Vec3& p : {Vec3(0, 0, 5), Vec3(1, 1, 5), Vec3(20, 0, 5), Vec3(50, 0, 0)}) {
    replay.interest_points.push_back({static_cast<std::uint32_t>(replay.interest_points.size()), p, Vec3::UnitZ()});
  }
  return replay;
}

sim::VehicleResult Vehicle(const std::string& name, const std::string& role, double distance_m, double own) {
  sim::VehicleResult v;
  v.name = name;
  v.role = role;
  v.distance_m = distance_m;
  v.best_record_sum = own;
  return v;
}

sim::ReplayVehicle At(const Vec3& p, const std::string& status, bool alive = true) {
  sim::ReplayVehicle v;
  v.position_m = p;
  v.status = status;
  v.alive = alive;
  return v;
}

// A: jurong leaves (-20, 0) for box 1 at 1 s, box 2 at 2 s, box 1 again at 3 s (not a new entry);
// changi, in box 2 from 1 s, is killed at 3 s. The GCS hears jurong at 0 and 1 s. Points 0 and 2.
RunFolder RunA() {
  RunFolder run{"runs/a", {}, HandReplay()};
  run.result.scenario = "hand";
  run.result.strategy = "caric";
  run.result.fleet = "1E1P";
  run.result.time_limit_s = 4;
  run.result.max_score = 4;
  run.result.score = 1.5;
  run.result.timeline = {{1, 0.5}, {2, 1.5}, {3, 1.5}, {4, 1.5}};
  run.result.vehicles = {Vehicle("jurong", "explorer", 60, 1.5), Vehicle("changi", "photographer", 20, 1.0)};
  run.result.vehicles[0].messages_sent = 10;
  run.result.vehicles[0].comm_bytes_sent = 2500;
  run.result.vehicles[1].alive = false;
  run.result.vehicles[1].killed_by_fault = true;
  const std::vector<std::pair<Vec3, std::string>> jurong = {{Vec3(-20, 0, 5), "transfer, take-off climb"},
                                                            {Vec3(0, 0, 5), "explore region box 1/2 to (0, 0, 5)"},
                                                            {Vec3(20, 0, 5), "explore region box 2/2"},
                                                            {Vec3(0, 0, 5), "return home to (1, 2, 3)"},
                                                            {Vec3(0, 0, 5), "return home"}};
  for (int t = 0; t <= 4; ++t) {
    sim::ReplayFrame f;
    f.time_s = t;
    f.vehicles = {At(jurong[t].first, jurong[t].second), At(Vec3(t == 0 ? 30 : 20, 0, 5), "inspect", t < 3)};
    if (t <= 1) f.links = {{0, 1}};
    if (t == 1) f.detections = {{0, 0.5f}};
    if (t == 2) f.detections = {{2, 1.0f}};
    run.replay.frames.push_back(f);
  }
  return run;
}

// B: jurong enters box 2 at 2 s only; sentosa (not in A) enters nothing. No planner status. Points 1,
// 2 and 3 (in no box); point 0 is recorded with 0, which is no detection.
RunFolder RunB() {
  RunFolder run{"runs/b", {}, HandReplay()};
  run.result.scenario = "hand";
  run.result.strategy = "coverage";
  run.result.fleet = "1E1P";
  run.result.time_limit_s = 4;
  run.result.max_score = 4;
  run.result.score = 1.2;
  run.result.timeline = {{1, 0.3}, {2, 0.3}, {3, 0.5}, {4, 1.2}};
  run.result.vehicles = {Vehicle("jurong", "explorer", 45.5, 0.3), Vehicle("sentosa", "photographer", 3, 0)};
  run.result.vehicles[0].messages_sent = 4;
  run.result.vehicles[0].comm_bytes_sent = 1000;
  for (int t = 0; t <= 4; ++t) {
    sim::ReplayFrame f;
    f.time_s = t;
    f.vehicles = {At(Vec3(t >= 2 ? 20 : 10, 0, 5), ""), At(Vec3(-30, 0, 5), "")};
    f.links = {{1, 0}, {1, 2}};
    if (t == 1) f.detections = {{1, 0.3f}, {0, 0.0f}};
    if (t == 3) f.detections = {{3, 0.2f}};
    if (t == 4) f.detections = {{2, 0.7f}};
    run.replay.frames.push_back(f);
  }
  return run;
}

TEST(CompareModes, TheStatusesLeadingWordsAreItsMode) {
  EXPECT_EQ(ModeOf("explore region box 1/2 to (3, 4, 5)"), "explore region box");
  EXPECT_EQ(ModeOf("transfer, take-off climb"), "transfer");
  EXPECT_EQ(ModeOf("return home to (1, 2, 3)"), "return home");
  EXPECT_EQ(ModeOf("map: route point 3/7"), "map");
  EXPECT_EQ(ModeOf("tour view 2/10"), "tour view");
  EXPECT_EQ(ModeOf("to waypoint 3/5"), "to waypoint");
  EXPECT_EQ(ModeOf("hold at the last waypoint"), "hold at the last waypoint");
  EXPECT_EQ(ModeOf(""), "(none)");
  EXPECT_EQ(ModeOf("42"), "(none)");
}

TEST(CompareFacts, EntriesModesAndLinksFromTheFrames) {
  const RunFacts a = ExtractFacts(RunA());
  ASSERT_EQ(a.vehicles.size(), 2u);
  const VehicleFacts& jurong = a.vehicles[0];
  EXPECT_EQ(jurong.entries, (std::vector<BoxEntry>{{0, 1.0}, {1, 2.0}}));
  // Each frame counts until the next; the last (4 s) counts 0.
  EXPECT_EQ(jurong.modes, (std::vector<ModeTime>{{"transfer", 1}, {"explore region box", 2}, {"return home", 1}}));
  EXPECT_DOUBLE_EQ(jurong.gcs_link_s, 2.0);
  // changi alive at 0, 1 and 2 s only.
  const VehicleFacts& changi = a.vehicles[1];
  EXPECT_EQ(changi.entries, (std::vector<BoxEntry>{{1, 1.0}}));
  EXPECT_EQ(changi.modes, (std::vector<ModeTime>{{"inspect", 3}}));
  EXPECT_FALSE(changi.alive);
  EXPECT_TRUE(changi.killed_by_fault);
  EXPECT_EQ(a.detected, (std::vector<bool>{true, false, true, false}));
  EXPECT_TRUE(a.has_status);
  EXPECT_EQ(PointBoxes(RunA().replay), (std::vector<int>{0, 0, 1, -1}));

  const RunFacts b = ExtractFacts(RunB());
  EXPECT_FALSE(b.has_status);
  EXPECT_EQ(b.detected, (std::vector<bool>{false, true, true, true}));
  EXPECT_DOUBLE_EQ(b.vehicles[0].gcs_link_s, 4.0);  // links written (1, 0): either order counts
  EXPECT_DOUBLE_EQ(b.vehicles[1].gcs_link_s, 0.0);
  EXPECT_TRUE(b.vehicles[1].entries.empty());
}

TEST(CompareRuns, PointsOnlyOneRunDetectedInAllAndPerBox) {
  const auto c = CompareRuns(RunA(), RunB());
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->detected_by_both, 1u);  // point 2
  EXPECT_EQ(c->only_a, 1u);            // point 0
  EXPECT_EQ(c->only_b, 2u);            // points 1 and 3
  EXPECT_EQ(c->boxes, (std::vector<BoxPoints>{{0, 2, 1, 1}, {1, 1, 0, 0}, {-1, 1, 0, 1}}));
  EXPECT_EQ(c->a.points_detected, 2u);
  EXPECT_EQ(c->b.points_detected, 3u);
  EXPECT_TRUE(c->modes_recorded);
  EXPECT_TRUE(c->notes.empty());
}

TEST(CompareRuns, VehiclesAreMatchedByNameAndThoseOfOneRunListedAsSuch) {
  const auto c = CompareRuns(RunA(), RunB());
  ASSERT_TRUE(c.ok()) << c.error().message;
  ASSERT_EQ(c->vehicles.size(), 3u);
  EXPECT_EQ(c->vehicles[0].name, "jurong");
  EXPECT_TRUE(c->vehicles[0].a && c->vehicles[0].b);
  EXPECT_EQ(c->vehicles[1].name, "changi");
  EXPECT_TRUE(c->vehicles[1].a && !c->vehicles[1].b);
  EXPECT_EQ(c->vehicles[2].name, "sentosa");
  EXPECT_TRUE(!c->vehicles[2].a && c->vehicles[2].b);

  const Table t = VehiclesTable(*c);
  ASSERT_EQ(t.rows.size(), 7u);  // jurong A, B, B - A; changi A, B; sentosa A, B
  EXPECT_EQ(t.rows[0], (std::vector<std::string>{"jurong", "A", "explorer", "yes", "60.0", "1.5", "10", "2.5", "2.0",
                                                 "1 at 1.0 s, 2 at 2.0 s"}));
  EXPECT_EQ(t.rows[1],
            (std::vector<std::string>{"", "B", "explorer", "yes", "45.5", "0.3", "4", "1.0", "4.0", "2 at 2.0 s"}));
  EXPECT_EQ(t.rows[2], (std::vector<std::string>{"", "B - A", "", "", "-14.5", "-1.2", "-6", "-1.5", "+2.0", ""}));
  EXPECT_EQ(t.rows[3][3], "killed");
  EXPECT_EQ(t.rows[4][2], "not in this run");
  EXPECT_EQ(t.rows[5][2], "not in this run");
  EXPECT_EQ(t.rows[6][9], "none");
  const Table modes = ModesTable(*c);
  EXPECT_EQ(modes.rows[0][2], "transfer 1.0 s, explore region box 2.0 s, return home 1.0 s");
  EXPECT_EQ(modes.rows[1][2], "(none) 4.0 s");
}

TEST(CompareRuns, ScoresAtTenTimesAndTheRunsTotals) {
  const auto c = CompareRuns(RunA(), RunB());
  ASSERT_TRUE(c.ok()) << c.error().message;
  const Table at = ScoreAtTable(*c);
  ASSERT_EQ(at.header.size(), 11u);
  EXPECT_EQ(at.header[1], "0.4 s");
  EXPECT_EQ(at.header[10], "4 s");
  EXPECT_EQ(at.rows[0][1], "0.0");  // before the first sample
  EXPECT_EQ(at.rows[0][5], "1.5");  // 2 s
  EXPECT_EQ(at.rows[1][8], "0.5");  // 3.2 s: the 3 s sample
  EXPECT_EQ(at.rows[1][10], "1.2");
  const Table runs = RunsTable(*c);
  EXPECT_EQ(runs.rows[2], (std::vector<std::string>{"B - A", "", "", "", "", "", "-0.3", "-7.5%", "+1", ""}));
  EXPECT_EQ(runs.rows[0][9], "1");
  EXPECT_EQ(runs.rows[1][9], "2");
}

TEST(CompareRuns, DifferentScenariosAreRefusedNamingBothFolders) {
  RunFolder other = RunB();
  other.result.scenario = "cranes";
  auto c = CompareRuns(RunA(), other);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().message, "runs/a (hand) and runs/b (cranes) fly different scenarios: nothing to compare");
  other = RunB();
  other.replay.interest_points[3].position_m.x() += 1;
  c = CompareRuns(RunA(), other);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("other interest points"), std::string::npos) << c.error().message;
  other = RunB();
  other.replay.boxes[1].size_m.z() = 20;
  c = CompareRuns(RunA(), other);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("other inspection boxes"), std::string::npos) << c.error().message;
  // Another time limit is compared, with a note.
  other = RunB();
  other.result.time_limit_s = 8;
  c = CompareRuns(RunA(), other);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->notes, (std::vector<std::string>{"different time limits: A 4 s, B 8 s"}));
}

TEST(CompareText, TablesAreAlignedColumnsWithoutTrailingBlanks) {
  const Table t{"t", {"name", "n", "what"}, {true, false, true}, {{"ab", "1", "x"}, {"a", "100", ""}}};
  EXPECT_EQ(TableText(t), "  name    n  what\n  ab      1  x\n  a     100\n");
  // Without planner statuses in either run, one line says so.
  RunFolder a = RunB();
  a.path = "runs/a";
  const auto c = CompareRuns(a, RunB());
  ASSERT_TRUE(c.ok());
  const std::string text = CompareText(*c);
  EXPECT_NE(text.find("\nmodes    neither run records planner statuses (phases or modes)\n"), std::string::npos)
      << text;
  EXPECT_EQ(text.find("time alive in each planner mode"), std::string::npos) << text;
}

}  // namespace
}  // namespace si::cli
