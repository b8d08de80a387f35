// `swarm-inspect bench --suite quick` with the real binary: every trial finishes, the files and plots are
// there (valid SVG with one curve per strategy), a second run resumes without re-running anything, and
// `bench collect` on the folder gives the same summary. SIGTERM to bench alone stops its trials and a
// rerun resumes. Bad input: one line, exit code 2.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/cli_run.h"
#include "test_util.h"

extern char** environ;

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

// The running (not zombie) children of `parent` whose command line holds `word`, from /proc.
std::vector<pid_t> RunningChildren(pid_t parent, const std::string& word) {
  std::vector<pid_t> out;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string stat = Read(entry.path() / "stat");
    const auto close = stat.rfind(')');  // the command name may hold spaces
    if (close == std::string::npos) continue;
    std::istringstream rest(stat.substr(close + 1));
    std::string state;
    long ppid = 0;
    rest >> state >> ppid;
    if (ppid != parent || state == "Z") continue;
    if (Read(entry.path() / "cmdline").find(word) == std::string::npos) continue;
    out.push_back(static_cast<pid_t>(std::stol(name)));
  }
  return out;
}

bool Alive(pid_t pid) {
  const std::string stat = Read("/proc/" + std::to_string(pid) + "/stat");
  if (stat.empty()) return false;
  const auto close = stat.rfind(')');
  return close != std::string::npos && stat.size() > close + 2 && stat[close + 2] != 'Z';
}

// As a scheduler or `kill PID` does: SIGTERM to the bench process alone, not to its process group.
TEST(BenchQuickTest, SigtermStopsEveryTrialAndARerunResumes) {
  testing::TempDir dir;
  // One short trial first, then three longer ones: with --jobs 2, the signal comes while two of the
  // long ones run and the third has not started.
  const auto suite = dir.Write("stop.yaml",
                               "name: stop\nexperiments:\n"
                               "  - {name: short, scenario: towers, time_limit_s: 20, fleets: [1E0P], strategies: [caric]}\n"
                               "  - {name: long, scenario: towers, time_limit_s: 300, fleets: [1E1P, 2E1P, 2E2P],"
                               " strategies: [caric]}\n");
  const auto out = dir / "b";
  const std::string cli = SI_CLI_PATH;
  std::vector<std::string> args = {cli, "bench", "--suite", suite.string(), "--jobs", "2", "--quiet",
                                   "--out", out.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string log = (dir / "bench.log").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t bench = -1;
  ASSERT_EQ(posix_spawn(&bench, cli.c_str(), &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);

  const auto short_result = out / "trials" / "000-short-towers-1E0P-caric-s0.json";
  std::vector<pid_t> trials;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    trials = RunningChildren(bench, "-long-");
    if (std::filesystem::exists(short_result) && trials.size() == 2) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(std::filesystem::exists(short_result)) << Read(log);
  ASSERT_EQ(trials.size(), 2u) << Read(log);

  ASSERT_EQ(kill(bench, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(waitpid(bench, &status, 0), bench);
  ASSERT_TRUE(WIFEXITED(status)) << Read(log);
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM) << Read(log);
  for (const pid_t t : trials) EXPECT_FALSE(Alive(t)) << "trial process " << t << " outlived bench";
  EXPECT_NE(Read(log).find("stopped by SIGTERM: 1 trials finished, 2 stopped mid-run, 1 not started"),
            std::string::npos)
      << Read(log);
  std::size_t results = 0;
  for (const auto& e : std::filesystem::directory_iterator(out / "trials")) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".failed.json"), std::string::npos) << "a stopped trial was recorded as failed: " << name;
    results += name.size() > 5 && name.substr(name.size() - 5) == ".json";
  }
  EXPECT_EQ(results, 1u);

  const CliRun again = RunCli("bench --suite " + suite.string() + " --jobs 2 --quiet --out " + out.string());
  ASSERT_EQ(again.exit_code, 0) << again.out;
  EXPECT_NE(again.out.find("1 trials had results already"), std::string::npos) << again.out;
  EXPECT_NE(again.out.find("4 trials: 4 ok, 0 failed, 0 missing"), std::string::npos) << again.out;
}

TEST(BenchQuickTest, EmitsSlurmAndParallelWithoutRunning) {
  testing::TempDir dir;
  const CliRun slurm = RunCli("bench --suite paper --emit slurm --out " + (dir / "s").string());
  ASSERT_EQ(slurm.exit_code, 0) << slurm.out;
  const std::string script = Read(dir / "s" / "bench.slurm");
  EXPECT_NE(script.find("#SBATCH --array=0-40"), std::string::npos);
  EXPECT_EQ(Count(script, " run --json --quiet "), 41u);
  const CliRun parallel = RunCli("bench --suite paper --emit parallel --out " + (dir / "p").string());
  ASSERT_EQ(parallel.exit_code, 0) << parallel.out;
  EXPECT_EQ(Count(Read(dir / "p" / "jobs.txt"), "\n"), 41u);
  // collect on a folder with no results: every trial is reported missing, not a crash.
  const CliRun collect = RunCli("bench collect " + (dir / "p").string());
  EXPECT_EQ(collect.exit_code, 0) << collect.out;
  EXPECT_NE(collect.out.find("41 missing"), std::string::npos) << collect.out;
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
