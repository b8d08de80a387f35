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
  // single UAV 6 + multi UAV 7 + ablation 6 x 3 + cranes 5 + hangar 5: every peer with the gimbal
  // along the heading and at the nearest surface.
  EXPECT_EQ(trials.size(), 41u);
  EXPECT_EQ(trials[0].strategy, "caric");
  EXPECT_TRUE(trials[0].single_box);
  EXPECT_EQ(trials[0].fleet, "1E0P");
  EXPECT_EQ(trials[2].strategy, "frontier-surface");
  EXPECT_EQ(trials[7].strategy, "racer-plus");
  EXPECT_EQ(trials[7].fleet, "2E3P");
  EXPECT_EQ(trials[7].time_limit_s, 900.0);
  EXPECT_EQ(trials[8].strategy, "racer-plus-surface");
  EXPECT_EQ(trials[11].strategy, "coverage");
  EXPECT_EQ(trials[12].strategy, "cyclops");
  EXPECT_EQ(trials[14].strategy, "coverage");  // ablation: each fleet with caric, coverage, cyclops
  EXPECT_EQ(trials[14].fleet, "1E0P");
  EXPECT_EQ(trials[15].strategy, "cyclops");
  EXPECT_EQ(trials[40].scenario, "hangar");
  EXPECT_EQ(trials[40].strategy, "cyclops");
}

TEST(SuiteTest, SafetySuiteRunsEveryInspectionStrategyOnThirtyStructuresAndTheBuiltIns) {
  auto suite = LoadSuite("safety");
  ASSERT_TRUE(suite.ok());
  ASSERT_TRUE(ValidateSuite(*suite, "safety").ok());
  const auto strategies = InspectionStrategies();
  EXPECT_EQ(std::count(strategies.begin(), strategies.end(), "hover"), 0);
  EXPECT_EQ(std::count(strategies.begin(), strategies.end(), "caric-reference"), 1);
  EXPECT_EQ(std::count(strategies.begin(), strategies.end(), "cyclops"), 1);
  // One trial per flight: the -surface rows fly as their base rows do.
  EXPECT_EQ(std::count(strategies.begin(), strategies.end(), "frontier-plus-surface"), 0);
  EXPECT_EQ(std::count(strategies.begin(), strategies.end(), "frontier-plus"), 1);
  EXPECT_EQ(strategies.size(), 7u);
  const auto trials = ExpandTrials(*suite, 1);
  const std::size_t n = strategies.size();
  ASSERT_EQ(trials.size(), 30 * n + 3 * n);
  EXPECT_EQ(trials[0].scenario, "random:1");
  EXPECT_EQ(trials[0].fleet, "2E3P");
  EXPECT_EQ(trials[0].time_limit_s, 300.0);
  EXPECT_EQ(trials[0].id, "000-random-random_1-2E3P-" + strategies[0] + "-s0");
  EXPECT_EQ(trials[n].scenario, "random:2");  // scenarios before strategies
  EXPECT_EQ(trials[30 * n - 1].scenario, "random:30");
  EXPECT_EQ(trials[30 * n].scenario, "towers");
  EXPECT_EQ(trials[30 * n].fleet, "");       // the scenario's own vehicles
  EXPECT_EQ(trials[30 * n].time_limit_s, 0.0);  // and its own limit
  EXPECT_EQ(trials.back().scenario, "hangar");
}

TEST(SuiteTest, StructuresSuiteRunsTheAblationAndThePeersOverThirtyStructures) {
  auto suite = LoadSuite("structures");
  ASSERT_TRUE(suite.ok());
  const auto trials = ExpandTrials(*suite, 1);
  const std::size_t n = InspectionStrategies().size();
  ASSERT_EQ(trials.size(), 30u * n + 30u * 6 * 3);
  EXPECT_EQ(trials[30 * n].experiment, "ablation");
  EXPECT_EQ(trials[30 * n].scenario, "random:1");
  EXPECT_EQ(trials[30 * n].fleet, "1E0P");
  // The peer comparison is the safety suite's first experiment, trial for trial (ids included).
  auto safety = LoadSuite("safety");
  ASSERT_TRUE(safety.ok());
  const auto safety_trials = ExpandTrials(*safety, 1);
  for (std::size_t i = 0; i < 30 * n; ++i) ASSERT_EQ(trials[i].id, safety_trials[i].id) << i;
}

TEST(SuiteTest, ScenarioRangesExpandAndBadOnesAreRefused) {
  auto range = ExpandScenarioRange("random:3..5");
  ASSERT_TRUE(range.ok());
  EXPECT_EQ(*range, (std::vector<std::string>{"random:3", "random:4", "random:5"}));
  auto plain = ExpandScenarioRange("random:7");
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(*plain, std::vector<std::string>{"random:7"});
  for (const char* bad : {"random:5..3", "random:a..3", "random:1..", "random:..4", "random:1..2000", "random:-1..2"}) {
    EXPECT_FALSE(ExpandScenarioRange(bad).ok()) << bad;
  }
  testing::TempDir dir;
  const auto file = dir.Write("r.yaml",
                              "name: r\nexperiments:\n  - name: a\n    scenarios: [towers, random:1..3]\n"
                              "    strategies: [caric]\n");
  auto suite = LoadSuite(file.string());
  ASSERT_TRUE(suite.ok()) << suite.error().message;
  EXPECT_EQ(suite->experiments[0].scenarios,
            (std::vector<std::string>{"towers", "random:1", "random:2", "random:3"}));
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"name: r\nexperiments:\n  - name: a\n    strategies: [caric]\n", "either 'scenario' or 'scenarios'"},
      {"name: r\nexperiments:\n  - name: a\n    scenario: towers\n    scenarios: [towers]\n    strategies: [caric]\n",
       "either 'scenario' or 'scenarios'"},
      {"name: r\nexperiments:\n  - name: a\n    scenarios: [random:9..2]\n    strategies: [caric]\n", "random:9..2"},
      {"name: r\nexperiments:\n  - name: a\n    scenarios: []\n    strategies: [caric]\n", "non-empty list"},
  };
  for (const auto& c : cases) {
    const auto bad_file = dir.Write("bad.yaml", c.text);
    auto bad = LoadSuite(bad_file.string());
    ASSERT_FALSE(bad.ok()) << c.text;
    EXPECT_NE(bad.error().message.find(c.message), std::string::npos) << bad.error().message;
    EXPECT_NE(bad.error().message.find("bad.yaml"), std::string::npos) << bad.error().message;
  }
}

TEST(SuiteTest, CaricRunsTheSameSuiteOnTheCaricScenarios) {
  auto suite = LoadSuite("paper");
  ASSERT_TRUE(suite.ok());
  const auto trials = ExpandTrials(WithCaricScenarios(*suite), 1);
  ASSERT_EQ(trials.size(), 41u);
  EXPECT_EQ(trials[0].scenario, "mbs");
  EXPECT_EQ(trials[0].id, "000-single-uav-mbs-1E0P-caric-s0");
  EXPECT_EQ(trials[31].scenario, "crane");
  EXPECT_EQ(trials[40].scenario, "hangar");
  const auto args = TrialArguments(trials[0], "/data/caric_mission", "/o/r.json");
  EXPECT_NE(std::find(args.begin(), args.end(), "--caric"), args.end());
}

TEST(SuiteTest, CaricSuiteFliesEveryInspectionStrategyOnMbsAndCrane) {
  auto suite = LoadSuite("caric");
  ASSERT_TRUE(suite.ok()) << suite.error().message;
  const std::size_t n = InspectionStrategies().size();
  ASSERT_EQ(suite->experiments.size(), 3u);
  EXPECT_EQ(CaricScenariosOf(*suite), (std::vector<std::string>{"mbs", "crane"}));
  const auto trials = ExpandTrials(*suite, 1);
  ASSERT_EQ(trials.size(), 3 * n);
  EXPECT_EQ(trials[0].scenario, "mbs");
  EXPECT_EQ(trials[0].fleet, "2E3P");
  EXPECT_DOUBLE_EQ(trials[0].time_limit_s, 852.585);
  EXPECT_EQ(trials[n].scenario, "crane");
  EXPECT_DOUBLE_EQ(trials[n].time_limit_s, 180.0);
  EXPECT_DOUBLE_EQ(trials[2 * n].time_limit_s, 600.0);
  // It names its CARIC sites: --caric leaves it as it is.
  EXPECT_EQ(ExpandTrials(WithCaricScenarios(*suite), 1)[0].id, trials[0].id);
}

TEST(SuiteTest, ASuiteThatMixesCaricSitesAndBuiltinsKeepsTheBuiltins) {
  testing::TempDir dir;
  const auto path = dir.Write("mixed.yaml",
                              "name: mixed\nexperiments:\n  - name: a\n    scenarios: [towers, mbs, random:3]\n"
                              "    strategies: [caric]\n");
  auto suite = LoadSuiteFile(path);
  ASSERT_TRUE(suite.ok()) << suite.error().message;
  EXPECT_EQ(CaricScenariosOf(*suite), std::vector<std::string>{"mbs"});
  const auto trials = ExpandTrials(WithCaricScenarios(*suite), 1);
  ASSERT_EQ(trials.size(), 3u);
  EXPECT_EQ(trials[0].scenario, "towers");
  EXPECT_EQ(trials[1].scenario, "mbs");
  EXPECT_EQ(trials[2].scenario, "random:3");
}

TEST(SuiteTest, MatrixOrderIsFleetsThenStrategiesThenSeeds) {
  Suite s;
  s.name = "t";
  s.experiments = {{"e", {"towers"}, false, 10.0, {"1E0P", "1E1P"}, {"caric", "hover"}}};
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
  s.experiments = {{"e", {"towers"}, false, 10.0, {"1E0P"}, {"caric", "hover"}}};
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
