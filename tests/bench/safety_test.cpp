// The safety table on hand-made outcomes: collisions by kind, near misses, moving survivors, the bar.

#include "bench/safety.h"

#include <gtest/gtest.h>

#include "sim/result.h"

namespace si::bench {
namespace {

TrialOutcome Trial(const std::string& id, const std::string& strategy) {
  TrialOutcome o;
  o.trial.id = id;
  o.trial.strategy = strategy;
  o.status = TrialStatus::kOk;
  o.vehicles = 5;
  o.vehicles_alive = 5;
  o.min_structure_distance_m = sim::kNearMissRange_m;
  o.min_separation_m = sim::kNearMissRange_m;
  return o;
}

TEST(SafetyTest, RowsSumCollisionsByKindAndKeepTheClosestApproaches) {
  std::vector<TrialOutcome> outcomes = {Trial("t0", "a"), Trial("t1", "a"), Trial("t2", "b"), Trial("t3", "b")};
  outcomes[0].min_structure_distance_m = 1.8;
  outcomes[0].min_separation_m = 2.4;
  outcomes[1].min_structure_distance_m = 1.2;  // a's closest to the structure
  outcomes[1].min_separation_m = 3.0;
  // b: one vehicle into the structure, two into each other (two events), one survivor still flying.
  outcomes[2].collisions = 3;
  outcomes[2].structure_collisions = 1;
  outcomes[2].survivors_moving = 1;
  outcomes[3].status = TrialStatus::kFailed;
  const auto rows = SafetyRows(outcomes);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].strategy, "a");
  EXPECT_EQ(rows[0].trials, 2);
  EXPECT_EQ(rows[0].vehicles, 10u);
  EXPECT_DOUBLE_EQ(rows[0].min_structure_distance_m, 1.2);
  EXPECT_EQ(rows[0].closest_structure_trial, "t1");
  EXPECT_DOUBLE_EQ(rows[0].min_separation_m, 2.4);
  EXPECT_EQ(rows[0].closest_separation_trial, "t0");
  EXPECT_TRUE(rows[0].problem_trials.empty());
  EXPECT_EQ(rows[1].trials, 1);
  EXPECT_EQ(rows[1].failed, 1);
  EXPECT_EQ(rows[1].structure_collisions, 1u);
  EXPECT_EQ(rows[1].vehicle_collisions, 2u);
  EXPECT_EQ(rows[1].gcs_collisions, 0u);
  EXPECT_EQ(rows[1].survivors_moving, 1u);
  ASSERT_EQ(rows[1].problem_trials.size(), 2u);
  EXPECT_EQ(rows[1].problem_trials[0], "t2: 3 collision events; 1 survivors moving");
  EXPECT_EQ(rows[1].problem_trials[1].rfind("t3: failed", 0), 0u) << rows[1].problem_trials[1];
  EXPECT_FALSE(SafetyBarMet(rows));
  EXPECT_TRUE(SafetyBarMet({rows[0]}));

  const std::string md = SafetyMarkdown(rows);
  EXPECT_NE(md.find("| a | 2 | 10 | 0 | 0 | 0 | 0 | 0 | 1.20 | 2.40 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| b | 1 (1 failed) | 5 | 1 | 2 | 0 | 1 | 0 | >= 10 | >= 10 |"), std::string::npos) << md;
  EXPECT_NE(md.find("- t2: 3 collision events; 1 survivors moving\n"), std::string::npos) << md;
}

TEST(SafetyTest, AVehicleOnTheGroundOrAPlannerErrorFailsTheBar) {
  std::vector<TrialOutcome> outcomes = {Trial("t0", "a"), Trial("t1", "a"), Trial("t2", "b")};
  outcomes[1].never_left_spawn = {"changi", "sentosa"};
  outcomes[2].planner_errors = {"jurong at 3.0 s: voxel index outside the map"};
  const auto rows = SafetyRows(outcomes);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].trials, 2);
  EXPECT_EQ(rows[0].failed, 0);
  EXPECT_EQ(rows[0].never_left_spawn, 2u);
  ASSERT_EQ(rows[0].problem_trials.size(), 1u);
  EXPECT_EQ(rows[0].problem_trials[0], "t1: never left its spawn: changi, sentosa");
  EXPECT_FALSE(SafetyBarMet({rows[0]}));
  EXPECT_EQ(rows[1].failed, 1);  // the planner threw: the trial counts as failed
  ASSERT_EQ(rows[1].problem_trials.size(), 1u);
  EXPECT_EQ(rows[1].problem_trials[0], "t2: planner error: jurong at 3.0 s: voxel index outside the map");
  EXPECT_FALSE(SafetyBarMet({rows[1]}));
  const std::string md = SafetyMarkdown(rows);
  EXPECT_NE(md.find("| a | 2 | 10 | 0 | 0 | 0 | 0 | 2 |"), std::string::npos) << md;
}

TEST(SafetyTest, AFailedTrialAloneFailsTheBar) {
  std::vector<TrialOutcome> outcomes = {Trial("t0", "a")};
  EXPECT_TRUE(SafetyBarMet(SafetyRows(outcomes)));
  outcomes[0].status = TrialStatus::kMissing;
  EXPECT_FALSE(SafetyBarMet(SafetyRows(outcomes)));
}

}  // namespace
}  // namespace si::bench
