// The scenario benchmark: a full `towers` mission, fleet 2E3P, 900 s of simulated time with the
// `waypoints` planner (the settings of the simulator issue's performance bar), on 1 and 2 threads.
// Reports the real-time factor and where the wall time goes.

#include <benchmark/benchmark.h>

#include <stdexcept>

#include "planners/registry.h"
#include "scenario/load.h"
#include "sim/mission.h"

namespace si {
namespace {

constexpr double kMissionTime_s = 900.0;

void BM_TowersMission(benchmark::State& state) {
  auto scenario = LoadScenario("towers", std::nullopt);
  if (!scenario) throw std::runtime_error(scenario.error().message);
  auto factory = planners::MakePlannerFactory("waypoints", std::nullopt);
  if (!factory) throw std::runtime_error(factory.error().message);
  sim::MissionConfig config;
  config.fleet = sim::FleetSize{2, 3};
  config.time_limit_s = kMissionTime_s;
  config.threads = static_cast<int>(state.range(0));
  sim::MissionResult last;
  for (auto _ : state) {
    auto result = sim::RunMission(**scenario, config, *factory);
    if (!result) throw std::runtime_error(result.error().message);
    last = *result;
  }
  const auto& p = last.profile;
  const double wall = last.wall_time_s;
  state.counters["real_time_factor"] = last.real_time_factor;
  state.counters["score"] = last.score;
  state.counters["lidar_pct"] = 100.0 * p.lidar_s / wall;
  state.counters["capture_pct"] = 100.0 * p.capture_s / wall;
  state.counters["topology_pct"] = 100.0 * p.topology_s / wall;
  state.counters["collision_pct"] = 100.0 * p.collision_s / wall;
  state.counters["planner_pct"] = 100.0 * p.planner_s / wall;
  state.counters["lidar_Mrays"] = static_cast<double>(p.lidar_rays) / 1e6;
  state.counters["capture_Mrays"] = static_cast<double>(p.capture_rays) / 1e6;
  state.counters["topology_Mrays"] = static_cast<double>(p.topology_rays) / 1e6;
}

BENCHMARK(BM_TowersMission)->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace si

BENCHMARK_MAIN();
