// The seed-strategy issue's bar on the built-in `towers`, 900 s, `caric` with its default configuration:
//  - every fleet of 1E0P, 1E1P, 1E2P, 2E2P, 2E3P ends without a collision, everyone alive and home;
//  - 2E3P enters every box and scores at least 25% of the maximum.
// Each mission is flown once and shared by the tests (about 100 s in all, Release).

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "towers_missions.h"

namespace si {
namespace {

constexpr double kLimit_s = 900.0;

const std::vector<sim::FleetSize>& Fleets() {
  static const std::vector<sim::FleetSize> fleets{{1, 0}, {1, 1}, {1, 2}, {2, 2}, {2, 3}};
  return fleets;
}

std::string Label(sim::FleetSize f) {
  return std::to_string(f.explorers) + "E" + std::to_string(f.photographers) + "P";
}

const Scenario& TowersScenario() {
  static const std::shared_ptr<const Scenario> scenario = testing::Towers();
  return *scenario;
}

// The mission of one fleet, flown on first use.
const sim::MissionResult& Mission(sim::FleetSize fleet) {
  static std::map<std::pair<int, int>, sim::MissionResult> flown;
  const auto key = std::make_pair(fleet.explorers, fleet.photographers);
  auto it = flown.find(key);
  if (it == flown.end()) it = flown.emplace(key, testing::FlyCaric(TowersScenario(), fleet, kLimit_s)).first;
  return it->second;
}

TEST(CaricFleets, EveryFleetEndsWithoutCollisionAndHome) {
  for (const sim::FleetSize& fleet : Fleets()) {
    SCOPED_TRACE(Label(fleet));
    const sim::MissionResult& r = Mission(fleet);
    EXPECT_TRUE(r.collisions.empty());
    EXPECT_EQ(r.vehicles_alive, static_cast<std::size_t>(fleet.explorers + fleet.photographers));
    testing::ExpectEveryoneHome(TowersScenario(), r, fleet);
    for (const auto& v : r.vehicles) EXPECT_TRUE(v.planner_error.empty()) << v.name << ": " << v.planner_error;
  }
}

// "The score does not drop as vehicles are added" is no longer asserted on this one structure (issue
// 14 §5: one deterministic run tuned until it held). With the separation rule that keeps caric's
// vehicles apart on random structures, towers 2E3P scores 1388.2 against 2E2P's 1418.4 at 900 s, and
// on random:1..6 at 300 s 2E3P beats 2E2P on 0 of 6 structures, 1E1P beats 1E0P on 1 of 6 (bench
// --suite structures measures the claims over 30). A claim that holds over structures is asserted
// there, on a sample, not here.

TEST(CaricFleets, Towers2E3PMeetsTheQualityBar) {
  const sim::MissionResult& r = Mission({2, 3});
  std::vector<bool> visited(TowersScenario().boxes().size(), false);
  for (const auto& v : r.vehicles) {
    for (int b : v.boxes_entered) visited[static_cast<std::size_t>(b)] = true;
  }
  for (std::size_t b = 0; b < visited.size(); ++b) EXPECT_TRUE(visited[b]) << "box " << b << " never entered";
  EXPECT_GE(r.score, 0.25 * r.max_score);
}

}  // namespace
}  // namespace si
