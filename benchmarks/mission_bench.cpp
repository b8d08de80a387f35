// The scenario benchmark: whole missions, fleet 2E3P, 900 s of simulated time, on 1 and 2 threads:
//   - `towers` with the `waypoints` planner (the simulator alone, planners nearly free);
//   - `towers-dense` (CARIC-size, 69 k triangles) and `cranes` with the seed strategy `caric`, the
//     speed bar of the simulator-core issue (>= 100x real time on 2 threads, >= 55x on 1).
// Reports the real-time factor, where the wall time goes (sections overlap on 2 threads: the lidar
// casts run while the planners decide) and the rays cast.

#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>

#include "scenario/load.h"
#include "sim/mission.h"
#include "strategies/registry.h"

namespace si {
namespace {

constexpr double kMissionTime_s = 900.0;

struct Case {
  const char* scenario;
  const char* strategy;
};
constexpr Case kCases[] = {{"towers", "waypoints"}, {"towers-dense", "caric"}, {"cranes", "caric"}};

void BM_Mission(benchmark::State& state) {
  const Case& c = kCases[state.range(0)];
  state.SetLabel(std::string(c.scenario) + " " + c.strategy);
  auto scenario = LoadScenario(c.scenario, std::nullopt);
  if (!scenario) throw std::runtime_error(scenario.error().message);
  auto factory = strategies::MakePlannerFactory(c.strategy, std::nullopt);
  if (!factory) throw std::runtime_error(factory.error().message);
  sim::MissionConfig config;
  config.strategy = c.strategy;
  config.fleet = sim::FleetSize{2, 3};
  config.time_limit_s = kMissionTime_s;
  config.threads = static_cast<int>(state.range(1));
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
  state.counters["planner_pct"] = 100.0 * p.planner_s / wall;
  state.counters["topology_pct"] = 100.0 * p.topology_s / wall;
  state.counters["capture_pct"] = 100.0 * p.capture_s / wall;
  state.counters["collision_pct"] = 100.0 * p.collision_s / wall;
  state.counters["lidar_Mrays"] = static_cast<double>(p.lidar_rays) / 1e6;
  state.counters["lidar_Mrays_per_s"] = static_cast<double>(p.lidar_rays) / 1e6 / p.lidar_s;
  state.counters["topology_Mrays"] = static_cast<double>(p.topology_rays) / 1e6;
}

BENCHMARK(BM_Mission)
    ->ArgsProduct({{0, 1, 2}, {1, 2}})
    ->ArgNames({"case", "threads"})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
}  // namespace si

BENCHMARK_MAIN();
