#include "planners/registry.h"

#include <array>
#include <memory>

#include "coverage/coverage_strategy.h"
#include "cyclops/cyclops_strategy.h"
#include "peers/frontier_explorer.h"
#include "peers/peer_strategies.h"
#include "peers/racer_planner.h"
#include "planners/hover.h"
#include "planners/waypoints.h"
#include "strategy/caric_strategy.h"

namespace si::planners {
namespace {

using ConfigFile = std::optional<std::filesystem::path>;

StrategyNeeds Nothing() { return {}; }

const std::array<StrategyRow, 9> kStrategies = {{
    {"waypoints", "fly each vehicle through a list of waypoints (none: hold at the spawn)", "the waypoint list",
     Nothing, MakeWaypointsFactory},
    {"hover", "take off and hold 3 m above the spawn", nullptr, Nothing, MakeHoverFactory},
    {"caric", "the paper's cooperative inspection strategy, this project's defaults", "a caric strategy config",
     Nothing, [](const ConfigFile& f) { return strategy::MakeCaricFactory(strategy::CaricConfig{}, f); }},
    {"caric-reference", "the paper's strategy with the values of the authors' reference code",
     "a caric strategy config", Nothing,
     [](const ConfigFile& f) { return strategy::MakeCaricFactory(strategy::CaricConfig::Reference(), f); }},
    {"frontier", "FUEL-like frontier exploration, every drone maps with a 4.5 m depth camera and photographs",
     nullptr, [] { return StrategyNeeds{peers::PeerDepthCamera(false), sim::CommMode::kLineOfSight}; },
     [](const ConfigFile&) { return Expected<sim::PlannerFactory>(peers::MakeFrontierFactory(peers::FuelConfig())); }},
    {"frontier-plus", "frontier with the lidar's range on the depth camera and unlimited comm", nullptr,
     [] { return StrategyNeeds{peers::PeerDepthCamera(true), sim::CommMode::kUnlimited}; },
     [](const ConfigFile&) {
       return Expected<sim::PlannerFactory>(peers::MakeFrontierFactory(peers::FuelPlusConfig()));
     }},
    {"racer-plus", "RACER-like: frontier-plus with the space split into cells the drones trade", nullptr,
     [] { return StrategyNeeds{peers::PeerDepthCamera(true), sim::CommMode::kUnlimited}; },
     [](const ConfigFile&) {
       return Expected<sim::PlannerFactory>(peers::MakeRacerFactory(peers::RacerPlannerConfig{}));
     }},
    {"coverage", "map from outside, then every drone tours a set cover of views of the mapped surface (in progress)",
     "a coverage strategy config", Nothing, coverage::MakeCoverageFactory},
    {"cyclops", "the CDC 2023 CARIC winner (clean-room): map once along a fixed route, then tour the faces of a 6 m lattice",
     "a cyclops strategy config", Nothing, cyclops::MakeCyclopsFactory},
}};

std::string Known() {
  std::string names;
  for (const auto& row : kStrategies) names += (names.empty() ? "" : ", ") + std::string(row.name);
  return names;
}

}  // namespace

std::span<const StrategyRow> Strategies() { return kStrategies; }

const StrategyRow* FindStrategy(std::string_view name) {
  for (const auto& row : kStrategies) {
    if (name == row.name) return &row;
  }
  return nullptr;
}

const std::vector<std::string>& StrategyNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& row : kStrategies) out.emplace_back(row.name);
    return out;
  }();
  return names;
}

Expected<StrategySetup> MakeStrategy(const std::string& strategy, const ConfigFile& config_file) {
  const StrategyRow* row = FindStrategy(strategy);
  if (row == nullptr) return Error{"unknown strategy '" + strategy + "' (available: " + Known() + ")"};
  if (config_file && row->config_file == nullptr) return Error{"strategy '" + strategy + "' takes no --strategy-config"};
  auto factory = row->make(config_file);
  if (!factory) return factory.error();
  const StrategyNeeds needs = row->needs();
  return StrategySetup{std::move(*factory), needs.depth_camera, needs.comm};
}

Expected<sim::PlannerFactory> MakePlannerFactory(const std::string& strategy, const ConfigFile& config_file) {
  const StrategyRow* row = FindStrategy(strategy);
  const StrategyNeeds needs = row != nullptr ? row->needs() : StrategyNeeds{};
  if (needs.depth_camera) {
    return Error{"strategy '" + strategy + "' needs a depth camera: use MakeStrategy"};
  }
  if (needs.comm) {
    return Error{"strategy '" + strategy + "' needs its own comm model: use MakeStrategy"};
  }
  auto setup = MakeStrategy(strategy, config_file);
  if (!setup) return setup.error();
  return std::move(setup->factory);
}

}  // namespace si::planners
