// ctest -L caric (issue 25): every inspection strategy on the public CARIC sites, mbs 2E3P for 852.585 s
// (bench --suite caric's mission) and crane 2E3P at 180 s (its own limit), read from the caric_mission
// checkout in $CARIC_DIR or beside this repository (../shared/caric_mission); SKIPPED when neither
// exists. Each flight must have no collision, no planner error, every vehicle away from its spawn at some
// time (sim/result.h, never_left_spawn) and every survivor home or holding still.
//
// A strategy that misses one of these today is marked below as a known failure, naming the issue that
// fixes it. A mark is checked both ways: the flight must still miss that check (a known failure that
// starts passing fails the test, so that its mark goes as soon as it can), and every check not marked
// must hold.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bench/suite.h"
#include "scenario/load.h"
#include "sim/mission.h"
#include "strategies/registry.h"
#include "test_util.h"

namespace si::bench {
namespace {

enum class Check { kNoCollision, kNoPlannerError, kEveryVehicleWentOut, kSurvivorsSettled };
constexpr Check kChecks[] = {Check::kNoCollision, Check::kNoPlannerError, Check::kEveryVehicleWentOut,
                             Check::kSurvivorsSettled};

const char* CheckName(Check c) {
  switch (c) {
    case Check::kNoCollision:
      return "no collision";
    case Check::kNoPlannerError:
      return "no planner error";
    case Check::kEveryVehicleWentOut:
      return "every vehicle away from its spawn";
    case Check::kSurvivorsSettled:
      return "every survivor home or holding still";
  }
  return "?";
}

struct KnownFailure {
  const char* site;
  const char* strategy;
  Check check;
  const char* issue;  // the issue that fixes it
};

// Measured at the commit that added this test (docs/caric-sites.md has the flights' details).
const std::vector<KnownFailure> kKnownFailures = {
#include "caric_known_failures.inc"
};

struct Site {
  const char* name;
  double time_limit_s;
};
constexpr Site kSites[] = {{"mbs", 852.585}, {"crane", 180.0}};

// What the flight missed, check by check, in words.
std::map<Check, std::string> Misses(const sim::MissionResult& r) {
  std::map<Check, std::string> out;
  for (const auto& c : r.collisions) {
    out[Check::kNoCollision] += c.vehicle + " hit " + c.other + " at " + std::to_string(c.time_s) + " s; ";
  }
  for (const auto& e : r.planner_errors) {
    out[Check::kNoPlannerError] += e.node + " at " + std::to_string(e.time_s) + " s: " + e.what + "; ";
  }
  for (const auto& v : r.vehicles) {
    if (v.never_left_spawn()) out[Check::kEveryVehicleWentOut] += v.name + " never left its spawn; ";
    if (v.alive && !v.ended_home && !v.ended_still) {
      out[Check::kSurvivorsSettled] += v.name + " still moving at " + std::to_string(v.final_speed_mps) + " m/s; ";
    }
  }
  return out;
}

class CaricSites : public ::testing::TestWithParam<std::string> {};

TEST_P(CaricSites, FliesSafelyOnMbsAndCrane) {
  const auto dir = testing::CaricMissionDir();
  if (!dir) GTEST_SKIP() << "no caric_mission checkout (set CARIC_DIR, or put it at ../shared/caric_mission)";
  const std::string strategy = GetParam();
  for (const Site& site : kSites) {
    SCOPED_TRACE(std::string(site.name) + " / " + strategy);
    auto scenario = LoadScenario(site.name, *dir);
    ASSERT_TRUE(scenario.ok()) << scenario.error().message;
    auto setup = strategies::MakeStrategy(strategy, std::nullopt);
    ASSERT_TRUE(setup.ok()) << setup.error().message;
    sim::MissionConfig config;
    config.strategy = strategy;
    config.time_limit_s = site.time_limit_s;
    config.threads = 1;
    config.fleet = sim::FleetSize{2, 3};
    if (setup->depth_camera) config.depth_camera = *setup->depth_camera;
    if (setup->comm) config.comm_mode = *setup->comm;
    auto result = sim::RunMission(**scenario, config, setup->factory);
    ASSERT_TRUE(result.ok()) << result.error().message;
    std::cout << site.name << " / " << strategy << ": score " << result->score << " of " << result->max_score << ", "
              << result->collisions.size() << " collision events\n";
    const auto misses = Misses(*result);
    for (const Check check : kChecks) {
      const auto known = std::find_if(kKnownFailures.begin(), kKnownFailures.end(), [&](const KnownFailure& k) {
        return site.name == std::string(k.site) && strategy == k.strategy && k.check == check;
      });
      const auto miss = misses.find(check);
      if (known == kKnownFailures.end()) {
        EXPECT_TRUE(miss == misses.end()) << CheckName(check) << ": " << miss->second;
      } else {
        EXPECT_TRUE(miss != misses.end()) << "the known failure '" << CheckName(check) << "' (" << known->issue
                                          << ") now passes: remove its mark from caric_known_failures.inc";
        if (miss != misses.end()) {
          std::cout << "  known failure (" << known->issue << "): " << CheckName(check) << ": " << miss->second << "\n";
        }
      }
    }
  }
}

std::string Name(const ::testing::TestParamInfo<std::string>& param) {
  std::string name = param.param;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(EveryInspectionStrategy, CaricSites, ::testing::ValuesIn(InspectionStrategies()), Name);

}  // namespace
}  // namespace si::bench
