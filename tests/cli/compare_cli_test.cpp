// `swarm-inspect compare` on real runs: a towers mission flown twice, once with a photographer killed
// half-way; what the kill changes is worked out below from the two result.json files. And its bad input:
// one line naming what and where, exit code 2.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "cli/cli_run.h"
#include "compare_html.h"
#include "compare_text.h"
#include "run_comparison.h"
#include "run_folder.h"
#include "test_util.h"

namespace si::cli {
namespace {

using si::testing::CountLines;
using si::testing::RunCli;

std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::size_t Occurrences(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

class CompareCli : public ::testing::Test {
 protected:
  // A: towers 1E2P, waypoints, 30 s. B: the same with a photographer killed at 15 s. H: hangar.
  static void SetUpTestSuite() {
    dir_ = std::make_unique<si::testing::TempDir>();
    const std::string run = "run --scenario towers --fleet 1E2P --strategy waypoints --time-limit 30 --quiet --out ";
    const auto a = RunCli(run + Path("a"));
    ASSERT_EQ(a.exit_code, 0) << a.out;
    // The photographer that scored the most in A: its captures after 15 s are gone in B.
    double best = -1;
    const auto result_a = nlohmann::json::parse(ReadAll(*dir_ / "a/result.json"));
    for (const auto& v : result_a["vehicles"]) {
      if (v["role"] != "photographer" || v["best_record_sum"].get<double>() <= best) continue;
      best = v["best_record_sum"].get<double>();
      killed_ = v["name"].get<std::string>();
    }
    const auto faults = dir_->Write(
        "kill.yaml", "format_version: 1\nfaults:\n  - {kind: kill, vehicle: " + killed_ + ", time_s: 15}\n");
    const auto b = RunCli(run + Path("b") + " --faults " + faults.string());
    ASSERT_EQ(b.exit_code, 0) << b.out;
    const auto h = RunCli("run --scenario hangar --strategy hover --time-limit 2 --quiet --out " + Path("h"));
    ASSERT_EQ(h.exit_code, 0) << h.out;
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static std::string Path(const std::string& name) { return (*dir_ / name).string(); }
  static nlohmann::json Result(const std::string& name) {
    return nlohmann::json::parse(ReadAll(*dir_ / name / "result.json"));
  }

  static std::unique_ptr<si::testing::TempDir> dir_;
  static std::string killed_;
};

std::unique_ptr<si::testing::TempDir> CompareCli::dir_;
std::string CompareCli::killed_;

TEST_F(CompareCli, AKilledPhotographerChangesOnlyItselfAndTakesPointsAway) {
  const auto a = LoadRunFolder(Path("a"));
  const auto b = LoadRunFolder(Path("b"));
  ASSERT_TRUE(a.ok() && b.ok());
  const auto c = CompareRuns(*a, *b);
  ASSERT_TRUE(c.ok()) << c.error().message;
  const auto ra = Result("a");
  const auto rb = Result("b");
  // Waypoints planners hear nobody: the kill changes nothing of the others, and B's GCS records are
  // A's less what the photographer would have uploaded after 15 s. So B detects a subset of A's points.
  EXPECT_EQ(c->a.points_detected, ra["points_detected"].get<std::size_t>());
  EXPECT_EQ(c->b.points_detected, rb["points_detected"].get<std::size_t>());
  EXPECT_EQ(c->only_b, 0u);
  EXPECT_EQ(c->detected_by_both, c->b.points_detected);
  EXPECT_EQ(c->only_a, c->a.points_detected - c->b.points_detected);
  EXPECT_GT(c->only_a, 0u);  // it scored after 15 s in A (the first points come at about 22 s)
  ASSERT_EQ(c->vehicles.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const VehiclePair& p = c->vehicles[i];
    ASSERT_TRUE(p.a && p.b) << p.name;
    // The boxes entered are those of result.json, in the order the replay shows.
    std::set<int> boxes;
    for (const BoxEntry& e : p.a->entries) boxes.insert(e.box);
    EXPECT_EQ(boxes, ra["vehicles"][i]["boxes_entered"].get<std::set<int>>()) << p.name;
    if (p.name == killed_) continue;
    EXPECT_EQ(p.a->entries, p.b->entries) << p.name;
    EXPECT_EQ(p.a->modes, p.b->modes) << p.name;
    EXPECT_EQ(p.a->distance_m, p.b->distance_m) << p.name;
    EXPECT_EQ(p.a->own_score, p.b->own_score) << p.name;
    // Alive throughout: its modes add up to the replay's span.
    double seconds = 0;
    for (const ModeTime& m : p.a->modes) seconds += m.seconds;
    EXPECT_NEAR(seconds, a->replay.frames.back().time_s - a->replay.frames.front().time_s, 1e-9) << p.name;
  }
  const auto killed_pair =
      std::find_if(c->vehicles.begin(), c->vehicles.end(), [&](const VehiclePair& p) { return p.name == killed_; });
  ASSERT_NE(killed_pair, c->vehicles.end());
  const VehiclePair& killed = *killed_pair;
  EXPECT_TRUE(killed.a->alive);
  EXPECT_FALSE(killed.b->alive);
  EXPECT_TRUE(killed.b->killed_by_fault);
  EXPECT_LT(killed.b->distance_m, killed.a->distance_m);
  EXPECT_LT(killed.b->own_score, killed.a->own_score);
  double alive_s = 0;
  for (const ModeTime& m : killed.b->modes) alive_s += m.seconds;
  EXPECT_NEAR(alive_s, 15.0, 0.11);  // frames about 10 Hz
  EXPECT_TRUE(c->notes.empty());
}

TEST_F(CompareCli, PrintsTheTextAndWritesTheSamePageEachTime) {
  const auto run = RunCli("compare " + Path("a") + " " + Path("b") + " --out " + Path("cmp"));
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const auto c = CompareRuns(*LoadRunFolder(Path("a")), *LoadRunFolder(Path("b")));
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(run.out, CompareText(*c) + "wrote " + Path("cmp") + "/compare.html\n");
  EXPECT_NE(run.out.find(killed_), std::string::npos);
  EXPECT_NE(run.out.find("killed"), std::string::npos);
  const std::string html = ReadAll(*dir_ / "cmp/compare.html");
  EXPECT_EQ(html, CompareHtml(*c));
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(Occurrences(html, "<svg id=\"score-plot\""), 1u);
  EXPECT_EQ(Occurrences(html, "<polyline class=\"curve\""), 2u);  // both score curves in one plot
  for (const char* banned : {"http://", "https://", "<script", "<link", "url("}) {
    EXPECT_EQ(html.find(banned), std::string::npos) << banned;
  }
  // Again, into another folder: the same bytes.
  const auto again = RunCli("compare " + Path("a") + " " + Path("b") + " --out " + Path("cmp2"));
  ASSERT_EQ(again.exit_code, 0) << again.out;
  EXPECT_EQ(ReadAll(*dir_ / "cmp2/compare.html"), html);
  // Without --out: the text only.
  const auto text = RunCli("compare " + Path("a") + " " + Path("b"));
  EXPECT_EQ(text.out, CompareText(*c));
}

TEST_F(CompareCli, BadInputIsOneLineNamingWhatAndWhereWithExitCode2) {
  namespace fs = std::filesystem;
  // A folder without result.json, a corrupt replay, a result.json without a key.
  fs::create_directories(*dir_ / "empty");
  fs::copy(*dir_ / "a", *dir_ / "corrupt", fs::copy_options::recursive);
  fs::resize_file(*dir_ / "corrupt/mission.replay", fs::file_size(*dir_ / "corrupt/mission.replay") / 2);
  fs::copy(*dir_ / "a", *dir_ / "nokey", fs::copy_options::recursive);
  auto result = Result("a");
  result.erase("score");
  dir_->Write("nokey/result.json", result.dump());
  const std::string a = Path("a");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {a + " " + Path("missing"), Path("missing") + ": no such folder"},
      {Path("missing") + " " + a, Path("missing") + ": no such folder"},
      {a + " " + Path("kill.yaml"), Path("kill.yaml") + ": not a folder"},
      {a + " " + Path("empty"), Path("empty") + "/result.json: missing"},
      {a + " " + Path("corrupt"), Path("corrupt") + "/mission.replay"},
      {a + " " + Path("nokey"), Path("nokey") + "/result.json: key 'score': expected a number"},
      {a + " " + Path("h"), a + " (towers) and " + Path("h") + " (hangar) fly different scenarios"},
      {a, "RUN_B"},
  };
  for (const auto& [args, needle] : cases) {
    const auto run = RunCli("compare " + args);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.out;
    EXPECT_EQ(CountLines(run.out), 1) << args << "\n" << run.out;
    EXPECT_NE(run.out.find(needle), std::string::npos) << args << "\n" << run.out;
  }
}

}  // namespace
}  // namespace si::cli
