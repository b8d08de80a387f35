// Suites: the built-ins, strict YAML files, the trial matrix and the per-trial command.

#include "bench/suite.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "bench/emit.h"
#include "test_util.h"

namespace si::bench {
namespace {

TEST(SuiteTest, PaperSuiteHasThePapersExperiments) {
  auto suite = LoadSuite("paper");
  ASSERT_TRUE(suite.ok());
  ASSERT_TRUE(ValidateSuite(*suite, "paper").ok());
  const auto trials = ExpandTrials(*suite, 1);
  // single UAV 4 + multi UAV 5 + ablation 6 x 3 + cranes 4 + hangar 4.
  EXPECT_EQ(trials.size(), 35u);
  EXPECT_EQ(trials[0].strategy, "caric");
  EXPECT_TRUE(trials[0].single_box);
  EXPECT_EQ(trials[0].fleet, "1E0P");
  EXPECT_EQ(trials[5].strategy, "racer-plus");
  EXPECT_EQ(trials[5].fleet, "2E3P");
  EXPECT_EQ(trials[5].time_limit_s, 900.0);
  EXPECT_EQ(trials[7].strategy, "coverage");
  EXPECT_EQ(trials[8].strategy, "cyclops");
  EXPECT_EQ(trials[10].strategy, "coverage");  // ablation: each fleet with caric, coverage, cyclops
  EXPECT_EQ(trials[10].fleet, "1E0P");
  EXPECT_EQ(trials[11].strategy, "cyclops");
  EXPECT_EQ(trials[34].scenario, "hangar");
  EXPECT_EQ(trials[34].strategy, "cyclops");
}

TEST(SuiteTest, CaricRunsTheSameSuiteOnTheCaricScenarios) {
  auto suite = LoadSuite("paper");
  ASSERT_TRUE(suite.ok());
  const auto trials = ExpandTrials(WithCaricScenarios(*suite), 1);
  ASSERT_EQ(trials.size(), 35u);
  EXPECT_EQ(trials[0].scenario, "mbs");
  EXPECT_EQ(trials[0].id, "000-single-uav-mbs-1E0P-caric-s0");
  EXPECT_EQ(trials[27].scenario, "crane");
  EXPECT_EQ(trials[34].scenario, "hangar");
  const auto args = TrialArguments(trials[0], "/data/caric_mission", "/o/r.json");
  EXPECT_NE(std::find(args.begin(), args.end(), "--caric"), args.end());
}

TEST(SuiteTest, MatrixOrderIsFleetsThenStrategiesThenSeeds) {
  Suite s;
  s.name = "t";
  s.experiments = {{"e", "towers", false, 10.0, {"1E0P", "1E1P"}, {"caric", "hover"}}};
  const auto trials = ExpandTrials(s, 2);
  ASSERT_EQ(trials.size(), 8u);
  EXPECT_EQ(trials[0].id, "000-e-towers-1E0P-caric-s0");
  EXPECT_EQ(trials[1].id, "001-e-towers-1E0P-caric-s1");
  EXPECT_EQ(trials[2].id, "002-e-towers-1E0P-hover-s0");
  EXPECT_EQ(trials[4].fleet, "1E1P");
  for (std::size_t i = 0; i < trials.size(); ++i) EXPECT_EQ(trials[i].index, i);
}

TEST(SuiteTest, TrialArgumentsAreARunJsonCommand) {
  Trial t;
  t.scenario = "towers";
  t.single_box = true;
  t.fleet = "1E0P";
  t.strategy = "frontier";
  t.seed = 3;
  t.time_limit_s = 900;
  const auto args = TrialArguments(t, "", "/x/t.json");
  const std::vector<std::string> expected = {
      "run",  "--json",     "--quiet",  "--threads", "1", "--scenario",   "towers", "--single-box",  "--fleet",
      "1E0P", "--strategy", "frontier", "--seed",    "3", "--time-limit", "900",    "--result-file", "/x/t.json"};
  EXPECT_EQ(args, expected);
  EXPECT_EQ(ShellQuote("a b'c"), "'a b'\\''c'");
  EXPECT_EQ(ShellQuote("plain/path-1.json"), "plain/path-1.json");
}

TEST(SuiteTest, SuiteFileIsReadStrictly) {
  testing::TempDir dir;
  const auto good = dir.Write("s.yaml",
                              "name: mine\nseeds: 2\nexperiments:\n"
                              "  - name: one\n    scenario: hangar\n    time_limit_s: 30\n"
                              "    strategies: [caric, frontier]\n");
  auto suite = LoadSuite(good.string());
  ASSERT_TRUE(suite.ok()) << suite.error().message;
  EXPECT_EQ(suite->seeds, 2);
  EXPECT_EQ(ExpandTrials(*suite, 0).size(), 4u);
  EXPECT_EQ(suite->experiments[0].fleets, std::vector<std::string>{""});

  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"name: m\nexperiments:\n  - name: a\n    scenario: towers\n    strategies: [caric]\n    colour: red\n",
       "colour"},
      {"name: m\nexperiments:\n  - name: a\n    scenario: towers\n    strategies: [nope]\n", "unknown strategy 'nope'"},
      {"name: m\nexperiments:\n  - name: a\n    scenario: towers\n    fleets: [3X]\n    strategies: [caric]\n",
       "fleet"},
      {"name: m\nseeds: 0\nexperiments: []\n", "seeds"},
      {"name: m\nexperiments:\n  - name: a b\n    scenario: towers\n    strategies: [caric]\n", "name"},
      {"experiments: []\n", "name"},
  };
  for (const auto& c : cases) {
    const auto file = dir.Write("bad.yaml", c.text);
    auto bad = LoadSuite(file.string());
    ASSERT_FALSE(bad.ok()) << c.text;
    EXPECT_NE(bad.error().message.find(c.message), std::string::npos) << bad.error().message;
    EXPECT_NE(bad.error().message.find("bad.yaml"), std::string::npos) << bad.error().message;
  }
  EXPECT_FALSE(LoadSuite("no-such-suite").ok());
}

TEST(EmitTest, SlurmAndParallelRunTheSameCommandAsTheLocalRunner) {
  Suite s;
  s.name = "t";
  s.experiments = {{"e", "towers", false, 10.0, {"1E0P"}, {"caric", "hover"}}};
  const auto trials = ExpandTrials(s, 1);
  const auto commands = TrialCommands(trials, "/bin/si", "", "/out");
  ASSERT_EQ(commands.size(), 2u);
  EXPECT_EQ(commands[0],
            "/bin/si run --json --quiet --threads 1 --scenario towers --fleet 1E0P --strategy caric --seed 0 "
            "--time-limit 10 --result-file /out/trials/000-e-towers-1E0P-caric-s0.json > /dev/null 2> "
            "/out/trials/000-e-towers-1E0P-caric-s0.log");
  const std::string slurm = SlurmScript(trials, "/bin/si", "", "/out", "t");
  EXPECT_NE(slurm.find("#SBATCH --array=0-1"), std::string::npos);
  EXPECT_NE(slurm.find("exec " + commands[1]), std::string::npos);
  const std::string parallel = ParallelJobs(trials, "/bin/si", "", "/out");
  EXPECT_NE(parallel.find(commands[0] + "\n"), std::string::npos);
  EXPECT_EQ(std::count(parallel.begin(), parallel.end(), '\n'), 2);
}

}  // namespace
}  // namespace si::bench
