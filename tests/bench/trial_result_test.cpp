// What bench reads back from a trial's result file: scores, collisions by kind, survivors, the vehicles
// that never left their spawn and the planners that threw.

#include "bench/trial_result.h"

#include <gtest/gtest.h>

#include "core/file.h"
#include "test_util.h"

namespace si::bench {
namespace {

TEST(TrialResultTest, AResultFileGivesTheOutcomeWithGroundedVehiclesAndPlannerErrors) {
  testing::TempDir dir;
  Trial trial;
  trial.id = "000-a-towers-2E3P-caric-s0";
  const std::string json = R"({"score": 12.5, "max_score": 100, "time_limit_s": 60,
    "collisions": [{"time_s": 3.0, "vehicle": "jurong", "other": "structure"},
                   {"time_s": 4.0, "vehicle": "changi", "other": "sentosa"},
                   {"time_s": 4.0, "vehicle": "sentosa", "other": "changi"}],
    "planner_errors": [{"time_s": 2.5, "node": "gcs", "what": "voxel index outside the map"}],
    "min_separation_m": 0.9, "vehicles_alive": 2,
    "vehicles": [{"name": "jurong", "alive": false, "never_left_spawn": false},
                 {"name": "raffles", "alive": true, "ended_home": true, "never_left_spawn": true},
                 {"name": "nanyang", "alive": true, "ended_still": false, "ended_home": false}],
    "timeline": [[0, 0], [1, 12.5]]})";
  ASSERT_TRUE(WriteFileAtomic(ResultPath(dir.path(), trial), json).ok());
  const TrialOutcome o = ReadOutcome(dir.path(), trial);
  ASSERT_EQ(o.status, TrialStatus::kOk) << o.error;
  EXPECT_DOUBLE_EQ(o.score, 12.5);
  EXPECT_EQ(o.collisions, 3u);
  EXPECT_EQ(o.structure_collisions, 1u);
  EXPECT_EQ(o.survivors_moving, 1u);  // nanyang
  EXPECT_EQ(o.never_left_spawn, std::vector<std::string>{"raffles"});
  EXPECT_EQ(o.planner_errors, std::vector<std::string>{"gcs at 2.5 s: voxel index outside the map"});
  EXPECT_EQ(o.vehicles, 3u);
  EXPECT_EQ(o.timeline.size(), 2u);
}

}  // namespace
}  // namespace si::bench
