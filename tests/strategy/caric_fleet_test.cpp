// The seed-strategy issue's bar on the built-in `towers`, 900 s, `caric` with its default configuration:
//  - every fleet of 1E0P, 1E1P, 1E2P, 2E2P, 2E3P ends without a collision, everyone alive and home;
//  - the score does not drop as vehicles are added (in that order);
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

TEST(CaricFleets, ScoreDoesNotDropAsVehiclesAreAdded) {
  for (std::size_t i = 1; i < Fleets().size(); ++i) {
    const sim::FleetSize smaller = Fleets()[i - 1];
    const sim::FleetSize larger = Fleets()[i];
    EXPECT_GE(Mission(larger).score, Mission(smaller).score) << Label(larger) << " vs " << Label(smaller);
  }
}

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
