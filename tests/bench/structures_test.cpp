// Spreads and claims over scenarios on hand-made outcomes, worked by hand.

#include "bench/structures.h"

#include <gtest/gtest.h>

#include <cmath>

namespace si::bench {
namespace {

TrialOutcome Trial(const std::string& experiment, const std::string& scenario, const std::string& strategy,
                   const std::string& fleet, double score, std::uint64_t seed = 0) {
  TrialOutcome o;
  o.trial.experiment = experiment;
  o.trial.scenario = scenario;
  o.trial.strategy = strategy;
  o.trial.fleet = fleet;
  o.trial.seed = seed;
  o.status = TrialStatus::kOk;
  o.score = score;
  o.max_score = 200.0;
  return o;
}

TEST(StructuresTest, SpreadIsOverScenariosOfTheSeedMeans) {
  // a on s1: seeds 40 and 60 -> 50 points = 25%; s2: 20%; s3: 60%. Mean 35%, sd sqrt((100+225+625)/2)
  // = sqrt(475), median 25%, min 20% on s2.
  const std::vector<TrialOutcome> outcomes = {
      Trial("e", "s1", "a", "2E3P", 40.0), Trial("e", "s1", "a", "2E3P", 60.0, 1), Trial("e", "s2", "a", "2E3P", 40.0),
      Trial("e", "s3", "a", "2E3P", 120.0), Trial("one", "towers", "a", "2E3P", 10.0)};
  const auto spreads = Spreads(outcomes);
  ASSERT_EQ(spreads.size(), 1u);  // the single-scenario experiment has none
  const Spread& s = spreads[0];
  EXPECT_EQ(s.scenarios, 3);
  EXPECT_NEAR(s.mean_pct, 35.0, 1e-12);
  EXPECT_NEAR(s.sd_pct, std::sqrt(475.0), 1e-12);
  EXPECT_NEAR(s.median_pct, 25.0, 1e-12);
  EXPECT_NEAR(s.min_pct, 20.0, 1e-12);
  EXPECT_NEAR(s.max_pct, 60.0, 1e-12);
  EXPECT_EQ(s.worst_scenario, "s2");
}

TEST(StructuresTest, ClaimsCountTheScenariosWhereTheyHold) {
  // One more vehicle: 1E1P over 1E0P on s1 and s3 (a tie on s2); strategies a vs b at 1E1P: b wins s1
  // and s2, a wins s3 -> "b > a" on 2 of 3.
  const std::vector<TrialOutcome> outcomes = {
      Trial("e", "s1", "a", "1E0P", 10), Trial("e", "s1", "a", "1E1P", 20), Trial("e", "s1", "b", "1E1P", 30),
      Trial("e", "s2", "a", "1E0P", 10), Trial("e", "s2", "a", "1E1P", 10), Trial("e", "s2", "b", "1E1P", 30),
      Trial("e", "s3", "a", "1E0P", 10), Trial("e", "s3", "a", "1E1P", 50), Trial("e", "s3", "b", "1E1P", 30),
      Trial("e", "s1", "a", "2E3P", 90)};  // 2E3P is not one vehicle more than anything here
  const auto claims = Claims(outcomes);
  ASSERT_EQ(claims.size(), 2u);
  EXPECT_EQ(claims[0].better, "a 1E1P");
  EXPECT_EQ(claims[0].worse, "a 1E0P");
  EXPECT_EQ(claims[0].holds, 2);
  EXPECT_EQ(claims[0].ties, 1);
  EXPECT_EQ(claims[0].compared, 3);
  EXPECT_EQ(claims[1].better, "b 1E1P");
  EXPECT_EQ(claims[1].worse, "a 1E1P");
  EXPECT_EQ(claims[1].holds, 2);
  EXPECT_EQ(claims[1].compared, 3);
  const std::string md = StructuresMarkdown(Spreads(outcomes), claims);
  EXPECT_NE(md.find("| e | a 1E1P > a 1E0P | 2 of 3 | 1 |"), std::string::npos) << md;
}

TEST(StructuresTest, AFailedTrialLeavesItsScenarioOutOfTheComparison) {
  std::vector<TrialOutcome> outcomes = {Trial("e", "s1", "a", "2E3P", 10), Trial("e", "s1", "b", "2E3P", 20),
                                        Trial("e", "s2", "a", "2E3P", 30), Trial("e", "s2", "b", "2E3P", 20)};
  outcomes[3].status = TrialStatus::kFailed;
  const auto claims = Claims(outcomes);
  ASSERT_EQ(claims.size(), 1u);
  EXPECT_EQ(claims[0].compared, 1);
  EXPECT_EQ(claims[0].better, "b");
  EXPECT_EQ(claims[0].holds, 1);
  const auto spreads = Spreads(outcomes);
  ASSERT_EQ(spreads.size(), 2u);
  EXPECT_EQ(spreads[1].scenarios, 1);
}

}  // namespace
}  // namespace si::bench
