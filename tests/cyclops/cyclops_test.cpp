// cyclops as a whole: its config file (strict keys, checked values) and a short towers mission in which
// the GCS's lattice reaches everyone, the explorers' blocked lists reach the photographers, every
// vehicle takes off and tours, and the same inputs give the same result.

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>

#include "cyclops/cyclops_config.h"
#include "mission_util.h"
#include "scenario/builtin/builtin.h"
#include "sim/mission.h"
#include "sim/result_json.h"
#include "strategies/registry.h"
#include "test_util.h"

namespace si::cyclops {
namespace {

TEST(CyclopsConfigTest, ReadsKeysStrictlyAndChecksValues) {
  auto c = ParseCyclopsConfig("grid_m: 5\nmerged_change_voxels: 10\n", "c.yaml");
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->grid_m, 5.0);
  EXPECT_EQ(c->merged_change_voxels, 10);
  EXPECT_EQ(c->explorer_tour_speed_mps, 3.5);  // the defaults of cyclops.md stay
  auto unknown = ParseCyclopsConfig("grid: 5\n", "c.yaml");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("grid"), std::string::npos) << unknown.error().message;
  EXPECT_NE(unknown.error().message.find("c.yaml"), std::string::npos) << unknown.error().message;
  CyclopsConfig bad;
  bad.grid_m = 0.0;
  EXPECT_FALSE(bad.Validate().ok());
  bad = CyclopsConfig{};
  bad.photographer_speed_floor_mps = -1.0;
  EXPECT_FALSE(bad.Validate().ok());
  EXPECT_TRUE(CyclopsConfig{}.Validate().ok());
}

sim::MissionResult Fly(double time_limit_s, const std::string& config_yaml = "") {
  return testing::FlyBuiltin("cyclops", "towers", sim::FleetSize{2, 3}, time_limit_s, config_yaml);
}

TEST(CyclopsMissionTest, MapsThenEveryVehicleToursAndScores) {
  // cyclops.md's own end (home 10 s before it): a 90 s mission is mostly touring.
  const std::string described = "home_way_factor: 0\n";
  const auto r = Fly(90.0, described);
  ASSERT_EQ(r.vehicles.size(), 5u);
  for (const auto& v : r.vehicles) {
    EXPECT_TRUE(v.planner_error.empty()) << v.name << ": " << v.planner_error;
    // Everyone leaves the ground (photographers only once a blocked list reached them) ...
    EXPECT_GT(v.distance_m, 10.0) << v.name;
  }
  // ... and the two explorers, side by side at the spawn with changi, did not touch it on take-off.
  for (const auto& c : r.collisions) EXPECT_NE(c.other, "changi") << c.vehicle << " at " << c.time_s;
  // The explorers broadcast their blocked lists (hundreds of cells, 2 bytes each, every second).
  EXPECT_GT(r.vehicles[0].comm_bytes_sent, 20000u);
  EXPECT_GT(r.vehicles[1].comm_bytes_sent, 20000u);
  EXPECT_GT(r.score, 100.0);
  EXPECT_EQ(sim::ResultToJson(r, "", false), sim::ResultToJson(Fly(90.0, described), "", false));
}

// Ours: the way home is allowed for, so that at the end every drone is there and holding still.
TEST(CyclopsMissionTest, EveryDroneIsHomeAndStillAtTheEnd) {
  const auto r = Fly(150.0);
  ASSERT_EQ(r.vehicles.size(), 5u);
  for (const auto& v : r.vehicles) {
    EXPECT_GT(v.distance_m, 10.0) << v.name;
    if (v.alive) {
      EXPECT_TRUE(v.ended_still) << v.name << " at " << v.final_speed_mps << " m/s";
    }
  }
}

}  // namespace
}  // namespace si::cyclops
