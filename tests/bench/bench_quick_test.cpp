// `swarm-inspect bench --suite quick` with the real binary: every trial finishes, the files and plots are
// there (valid SVG with one curve per strategy), a second run resumes without re-running anything, and
// `bench collect` on the folder gives the same summary. Bad input: one line, exit code 2.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "cli/cli_run.h"
#include "test_util.h"

namespace si {
namespace {

using testing::CliRun;
using testing::RunCli;

std::string Read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}

TEST(BenchQuickTest, RunsEveryTrialAndWritesTheReport) {
  testing::TempDir dir;
  const auto out = dir / "q";
  const CliRun run = RunCli("bench --suite quick --jobs 2 --quiet --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.out;

  const std::string jsonl = Read(out / "trials.jsonl");
  std::istringstream lines(jsonl);
  std::string line;
  std::vector<nlohmann::json> results;
  while (std::getline(lines, line)) results.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(results.size(), 7u);  // 3 single-UAV + 2 multi-UAV + 2 ablation
  const std::vector<std::string> strategies = {"caric",      "frontier", "frontier-plus", "caric",
                                               "racer-plus", "caric",    "caric"};
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    ASSERT_TRUE(r.contains("score")) << "trial " << i << " did not finish: " << r.dump();
    EXPECT_EQ(r["strategy"], strategies[i]) << i;  // matrix order
    for (const auto& v : r["vehicles"]) EXPECT_EQ(v["planner_error"], "") << i << " " << v.dump();
  }
  EXPECT_EQ(results[0]["config"]["single_box"], true);
  EXPECT_EQ(results[2]["config"]["depth_camera"]["max_range_m"], 50.0);
  EXPECT_EQ(results[1]["config"]["depth_camera"]["max_range_m"], 4.5);
  EXPECT_EQ(results[4]["comm_mode"], "unlimited");

  const std::string csv = Read(out / "summary.csv");
  EXPECT_EQ(Count(csv, "\n"), 8u);
  EXPECT_EQ(Count(csv, ",ok,"), 7u);

  const std::string single = Read(out / "score_vs_time_single-uav.svg");
  EXPECT_EQ(single.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_EQ(single.substr(single.size() - 7), "</svg>\n");
  EXPECT_EQ(Count(single, "<polyline class=\"curve\""), 3u);
  for (const char* s : {"data-label=\"caric\"", "data-label=\"frontier\"", "data-label=\"frontier-plus\""}) {
    EXPECT_NE(single.find(s), std::string::npos) << s;
  }
  const std::string multi = Read(out / "score_vs_time_multi-uav.svg");
  EXPECT_EQ(Count(multi, "<polyline class=\"curve\""), 2u);
  const std::string bars = Read(out / "final_score_by_fleet_ablation.svg");
  EXPECT_EQ(Count(bars, "<rect class=\"bar\""), 2u);

  // Resume: nothing is run again; collect gives the same summary.
  const CliRun again = RunCli("bench --suite quick --jobs 2 --quiet --out " + out.string());
  ASSERT_EQ(again.exit_code, 0) << again.out;
  EXPECT_NE(again.out.find("7 trials had results already"), std::string::npos) << again.out;
  std::filesystem::remove(out / "summary.csv");
  const CliRun collect = RunCli("bench collect " + out.string());
  ASSERT_EQ(collect.exit_code, 0) << collect.out;
  EXPECT_EQ(Read(out / "summary.csv"), csv);
}

TEST(BenchQuickTest, EmitsSlurmAndParallelWithoutRunning) {
  testing::TempDir dir;
  const CliRun slurm = RunCli("bench --suite paper --emit slurm --out " + (dir / "s").string());
  ASSERT_EQ(slurm.exit_code, 0) << slurm.out;
  const std::string script = Read(dir / "s" / "bench.slurm");
  EXPECT_NE(script.find("#SBATCH --array=0-25"), std::string::npos);
  EXPECT_EQ(Count(script, " run --json --quiet "), 26u);
  const CliRun parallel = RunCli("bench --suite paper --emit parallel --out " + (dir / "p").string());
  ASSERT_EQ(parallel.exit_code, 0) << parallel.out;
  EXPECT_EQ(Count(Read(dir / "p" / "jobs.txt"), "\n"), 26u);
  // collect on a folder with no results: every trial is reported missing, not a crash.
  const CliRun collect = RunCli("bench collect " + (dir / "p").string());
  EXPECT_EQ(collect.exit_code, 0) << collect.out;
  EXPECT_NE(collect.out.find("26 missing"), std::string::npos) << collect.out;
}

TEST(BenchQuickTest, BadInputIsOneLineAndExitCode2) {
  testing::TempDir dir;
  const auto bad = dir.Write(
      "bad.yaml", "name: x\nexperiments:\n  - name: a\n    scenario: towers\n    strategies: [caric]\n    oops: 1\n");
  for (const std::string& args :
       {std::string("bench"), std::string("bench --suite nosuch"), std::string("bench --suite quick --jobs 0"),
        std::string("bench --suite quick --emit pbs"), std::string("bench --suite quick --seeds -1"),
        "bench --suite " + bad.string(), "bench collect " + dir.path().string(),
        std::string("bench collect /nonexistent"),
        std::string("run --strategy frontier-plus --comm line-of-sight --time-limit 1"),
        "run --strategy racer-plus --strategy-config " + bad.string()}) {
    const CliRun run = RunCli(args);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.out;
    EXPECT_EQ(Count(run.out, "\n"), 1u) << args << "\n" << run.out;
  }
}

}  // namespace
}  // namespace si
