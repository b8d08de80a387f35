// Runs the real swarm-inspect binary: exit codes, one-line errors, JSON output.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "cli/cli_run.h"
#include "core/file.h"
#include "test_util.h"

namespace si {
namespace {

using testing::CliRun;
using testing::CountLines;
using testing::RunCli;

TEST(CliTest, ScenarioListNamesBuiltinsAndCaric) {
  const CliRun run = RunCli("scenario list");
  EXPECT_EQ(run.exit_code, 0) << run.out;
  for (const char* name : {"towers", "cranes", "hangar", "mbs", "crane", "random:<seed>"}) {
    EXPECT_NE(run.out.find(name), std::string::npos) << name;
  }
}

TEST(CliTest, StrategyListShowsEveryRowOfTheTable) {
  const CliRun run = RunCli("strategy list");
  EXPECT_EQ(run.exit_code, 0);
  for (const char* name : {"waypoints", "hover", "caric", "caric-reference", "frontier", "frontier-surface",
                           "frontier-plus", "frontier-plus-surface", "racer-plus", "racer-plus-surface"}) {
    EXPECT_NE(run.out.find(std::string(name) + " "), std::string::npos) << name;
  }
  EXPECT_NE(run.out.find("needs: depth camera 4.5 m, comm line-of-sight"), std::string::npos);
}

TEST(CliTest, InfoJsonHasTheDocumentedKeys) {
  const CliRun run = RunCli("scenario info --scenario hangar --json");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const auto json = nlohmann::json::parse(run.out);
  for (const char* key : {"triangles", "boxes", "interest_points", "vehicles", "time_limit_s", "r_des_mm_per_px"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_EQ(json["r_des_mm_per_px"], 1.0);
  EXPECT_EQ(json["vehicles"].size(), 3u);
  EXPECT_GT(json["triangles"].get<int>(), 0);
}

TEST(CliTest, DefaultScenarioIsTowers) {
  const CliRun run = RunCli("scenario info");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("scenario towers"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("interest points"), std::string::npos);
}

TEST(CliTest, BadInputIsOneLineAndExitCode2) {
  for (const char* args : {"scenario info --scenario castle", "scenario info --scenario mbs",
                           "scenario info --caric /nonexistent/folder --scenario mbs", "scenario info --bogus",
                           "scenario frobnicate", "launch", "scenario export towers"}) {
    const CliRun run = RunCli(args);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.out;
    EXPECT_EQ(CountLines(run.out), 1) << args << "\n" << run.out;
  }
}

TEST(CliTest, BadScenarioFileNamesTheFile) {
  testing::TempDir dir;
  const auto path = dir.Write("broken.yaml", "format_version: 1\nname: x\n");
  const CliRun run = RunCli("scenario info --scenario " + path.string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.out.find("broken.yaml"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("missing required key 'meshes'"), std::string::npos) << run.out;
}

TEST(CliTest, ExportWritesFilesThatInfoReads) {
  testing::TempDir dir;
  const CliRun exported = RunCli("scenario export hangar --out " + (dir / "out").string());
  ASSERT_EQ(exported.exit_code, 0) << exported.out;
  const CliRun info = RunCli("scenario info --json --scenario " + (dir / "out" / "hangar.yaml").string());
  ASSERT_EQ(info.exit_code, 0) << info.out;
  const CliRun builtin = RunCli("scenario info --json --scenario hangar");
  auto a = nlohmann::json::parse(info.out);
  auto b = nlohmann::json::parse(builtin.out);
  a.erase("source");
  b.erase("source");
  EXPECT_EQ(a, b);
}

TEST(CliTest, RunJsonHasTheDocumentedKeysAndOutWritesFiles) {
  testing::TempDir dir;
  const CliRun run =
      RunCli("run --scenario hangar --strategy hover --time-limit 5 --quiet --json --out " + (dir / "r").string());
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const auto json = nlohmann::json::parse(run.out);
  for (const char* key :
       {"scenario", "strategy", "fleet", "seed", "time_limit_s", "score", "max_score", "points_detected", "collisions",
        "vehicles_alive", "comm_bytes", "wall_time_s", "real_time_factor", "timeline"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_EQ(json["scenario"], "hangar");
  EXPECT_EQ(json["fleet"], "1E2P");
  EXPECT_EQ(json["vehicles_alive"], 3);
  EXPECT_EQ(json["timeline"].size(), 6u);
  for (const char* file : {"result.json", "timeline.csv", "mission.replay"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "r" / file)) << file;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "r" / "mission.replay.tmp"));
}

TEST(CliTest, RunNamesVehiclesThatNeverLeftTheirSpawnAndReplayDumpShowsTheirStatus) {
  testing::TempDir dir;
  // hover climbs straight up over its spawn: nobody goes 2 m out.
  const CliRun run = RunCli("run --scenario hangar --strategy hover --time-limit 5 --quiet --out " + (dir / "r").string());
  ASSERT_EQ(run.exit_code, 0) << run.out;
  for (const char* name : {"jurong", "sentosa", "changi"}) {
    EXPECT_NE(run.out.find(std::string("NEVER LEFT ITS SPAWN: ") + name + "\n"), std::string::npos) << run.out;
  }
  const auto result = nlohmann::json::parse(ReadFile(dir / "r" / "result.json").value());
  EXPECT_TRUE(result["planner_errors"].empty());
  EXPECT_TRUE(result["vehicles"][0]["never_left_spawn"].get<bool>());
  EXPECT_GT(result["vehicles"][0]["max_climb_m"].get<double>(), 1.0);
  EXPECT_LT(result["vehicles"][0]["max_departure_m"].get<double>(), 2.0);

  const CliRun dump = RunCli("replay dump " + (dir / "r").string() + " --vehicle sentosa --every 1");
  ASSERT_EQ(dump.exit_code, 0) << dump.out;
  EXPECT_GE(CountLines(dump.out), 5) << dump.out;  // a line a second at least, for 5 s
  EXPECT_NE(dump.out.find("sentosa"), std::string::npos) << dump.out;
  EXPECT_EQ(dump.out.find("jurong"), std::string::npos) << dump.out;
  const CliRun nobody = RunCli("replay dump " + (dir / "r").string() + " --vehicle nobody");
  EXPECT_EQ(nobody.exit_code, 2) << nobody.out;
  EXPECT_EQ(CountLines(nobody.out), 1) << nobody.out;
  const CliRun missing = RunCli("replay dump " + (dir / "nothing").string());
  EXPECT_EQ(missing.exit_code, 2) << missing.out;
}

TEST(CliTest, CaricSitesWithoutACheckoutAreOneLineAndExitCode2) {
  for (const char* args : {"bench --suite caric --quiet", "run --scenario mbs --quiet"}) {
    const CliRun run = RunCli(args);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.out;
    EXPECT_EQ(CountLines(run.out), 1) << args << "\n" << run.out;
    EXPECT_NE(run.out.find("--caric DIR"), std::string::npos) << args << "\n" << run.out;
  }
}

TEST(CliTest, RunRejectsBadFlagsWithExitCode2) {
  for (const char* args : {"run --fleet 2X3P --quiet", "run --strategy teleport --quiet", "run --time-limit -5 --quiet",
                           "run --time-limit abc --quiet", "run --comm radio --quiet", "run --threads -1 --quiet",
                           "run --strategy-config /nonexistent.yaml --quiet"}) {
    const CliRun run = RunCli(args);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.out;
    EXPECT_EQ(CountLines(run.out), 1) << args << "\n" << run.out;
  }
}

TEST(CliTest, RosRejectsBadFlagsAndAMissingMasterWithExitCode2) {
  for (const char* args : {"ros --rate -1 --quiet", "ros --rate abc --quiet", "ros --startup-wait 9999 --quiet",
                           "ros --time-limit -5 --quiet", "ros --fleet 2X3P --quiet"}) {
    const CliRun run = RunCli(args);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.out;
    EXPECT_EQ(CountLines(run.out), 1) << args << "\n" << run.out;
  }
  // Nobody listens on port 1: built with ROS, there is no master there; built without, it says how to
  // get ROS. Either way one line naming ROS, exit 2, and no mission files.
  testing::TempDir dir;
  const CliRun run = RunCli("ros --scenario hangar --quiet --startup-wait 0 --out " + (dir / "r").string(),
                            "ROS_MASTER_URI=http://127.0.0.1:1 ");
  EXPECT_EQ(run.exit_code, 2) << run.out;
  EXPECT_EQ(CountLines(run.out), 1) << run.out;
  EXPECT_NE(run.out.find("ROS"), std::string::npos) << run.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "r" / "result.json"));
}

TEST(CliTest, RunFaultsFileIsCheckedAndRecorded) {
  testing::TempDir dir;
  const auto write = [&](const std::string& name, const std::string& text) {
    const auto path = dir / name;
    FILE* f = std::fopen(path.c_str(), "w");
    std::fputs(text.c_str(), f);
    std::fclose(f);
    return path.string();
  };
  // A name that is not in the fleet, an unknown key, a reversed interval: one line naming the file.
  for (const auto& [name, text, needle] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"who.yaml", "format_version: 1\nfaults:\n  - {kind: kill, vehicle: raffles, time_s: 2}\n", "raffles"},
           {"key.yaml", "format_version: 1\nfaults:\n  - {kind: kill, vehicle: jurong, time_s: 2, at: 2}\n", "at"},
           {"rev.yaml", "format_version: 1\nfaults:\n  - {kind: stop_lidar, vehicle: jurong, from_s: 5, to_s: 1}\n",
            "to_s"}}) {
    const std::string file = write(name, text);
    const CliRun run = RunCli("run --scenario hangar --strategy hover --time-limit 5 --quiet --faults " + file);
    EXPECT_EQ(run.exit_code, 2) << run.out;
    EXPECT_EQ(CountLines(run.out), 1) << run.out;
    EXPECT_NE(run.out.find(name), std::string::npos) << run.out;
    EXPECT_NE(run.out.find(needle), std::string::npos) << run.out;
  }
  // A good schedule: the kill happens and is in the result, with the schedule in the config.
  const std::string good =
      write("good.yaml", "format_version: 1\nfaults:\n  - {kind: kill, vehicle: changi, time_s: 2}\n");
  const CliRun run = RunCli("run --scenario hangar --strategy hover --time-limit 5 --quiet --json --faults " + good);
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_EQ(json["vehicles_alive"], 2);
  ASSERT_EQ(json["faults"].size(), 1u);
  EXPECT_EQ(json["faults"][0]["what"], "kill changi");
  EXPECT_DOUBLE_EQ(json["faults"][0]["time_s"].get<double>(), 2.0);
  EXPECT_EQ(json["config"]["faults"]["kills"][0]["vehicle"], "changi");
}

TEST(CliTest, ScoreViewFacingTheTowersScores) {
  // Look at the first tower from 4 m outside its box.
  const CliRun info = RunCli("scenario info --scenario towers --json");
  ASSERT_EQ(info.exit_code, 0);
  const auto box = nlohmann::json::parse(info.out)["boxes"][0];
  const double cx = box["center_m"][0], cy = box["center_m"][1];
  // Stand south of the tower's box (−y), 20 m below its top, looking north (+y, yaw 90°).
  const double y = cy - box["size_m"][1].get<double>() / 2 - 4.0;
  const std::string pose = std::to_string(cx) + "," + std::to_string(y) + ",20,90";
  const CliRun run = RunCli("score-view --scenario towers --json --pose " + pose + " --gimbal 0,0");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const auto json = nlohmann::json::parse(run.out);
  ASSERT_GT(json["points"].size(), 0u) << run.out;
  double total = 0.0;
  for (const auto& p : json["points"]) {
    EXPECT_GE(p["score"].get<double>(), 0.2);
    EXPECT_NEAR(p["score"].get<double>(), p["q_blur"].get<double>() * p["q_res"].get<double>(), 1e-12);
    total += p["score"].get<double>();
  }
  EXPECT_NEAR(json["total"].get<double>(), total, 1e-9);
  // Moving fast sideways blurs: the total drops.
  const CliRun blurred =
      RunCli("score-view --scenario towers --json --pose " + pose + " --gimbal 0,0 --velocity 8,0,0");
  ASSERT_EQ(blurred.exit_code, 0);
  EXPECT_LT(nlohmann::json::parse(blurred.out)["total"].get<double>(), total);
}

TEST(CliTest, ScoreViewBadListsNameTheFlag) {
  for (const char* args : {"score-view --pose 1,2,3 --gimbal 0,0", "score-view --pose 1,2,3,x --gimbal 0,0",
                           "score-view --pose 1,2,3,4 --gimbal 0",
                           "score-view --pose 1,2,3,4 --gimbal 0,0 --velocity nan,0,0", "score-view --gimbal 0,0"}) {
    const CliRun run = RunCli(args);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.out;
    EXPECT_EQ(CountLines(run.out), 1) << args << "\n" << run.out;
  }
  const CliRun run = RunCli("score-view --pose 1,2,3 --gimbal 0,0");
  EXPECT_NE(run.out.find("--pose"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace si
