#include "strategies/registry.h"

#include <memory>

#include "caric/caric_strategy.h"
#include "coverage/coverage_strategy.h"
#include "cyclops/cyclops_strategy.h"
#include "peers/frontier_explorer.h"
#include "peers/peer_strategies.h"
#include "peers/racer_planner.h"
#include "strategies/hover.h"
#include "strategies/waypoints.h"

namespace si::strategies {
namespace {

using ConfigFile = std::optional<std::filesystem::path>;

StrategyNeeds Nothing() { return {}; }
StrategyNeeds LineOfSightDepth() { return {peers::PeerDepthCamera(false), sim::CommMode::kLineOfSight}; }
StrategyNeeds UnlimitedDepth() { return {peers::PeerDepthCamera(true), sim::CommMode::kUnlimited}; }

using peers::GimbalAim;
Expected<sim::PlannerFactory> Frontier(bool plus, GimbalAim aim, const ConfigFile& file) {
  return peers::MakeFrontierFactory(plus ? peers::FuelPlusConfig() : peers::FuelConfig(), aim, file);
}

// The table's size is counted by the compiler.
const StrategyRow kStrategies[] = {
    {.name = "waypoints",
     .summary = "fly each vehicle through a list of waypoints (none: hold at the spawn)",
     .config_file = "the waypoint list",
     .needs = Nothing,
     .make = MakeWaypointsFactory,
     .inspects = false},
    {.name = "hover",
     .summary = "take off and hold 3 m above the spawn",
     .config_file = nullptr,
     .needs = Nothing,
     .make = MakeHoverFactory,
     .inspects = false},
    {.name = "caric",
     .summary = "the paper's cooperative inspection strategy, this project's defaults",
     .config_file = "a caric strategy config",
     .needs = Nothing,
     .make = [](const ConfigFile& f) { return caric::MakeCaricFactory(caric::CaricConfig{}, f); },
     .inspects = true},
    {.name = "caric-reference",
     .summary = "the paper's strategy with the values of the authors' reference code",
     .config_file = "a caric strategy config",
     .needs = Nothing,
     .make = [](const ConfigFile& f) { return caric::MakeCaricFactory(caric::CaricConfig::Reference(), f); },
     .inspects = true},
    {.name = "frontier",
     .summary = "FUEL-like frontier exploration: every drone maps with a body-fixed 4.5 m depth camera and "
                "photographs, gimbal along the heading",
     .config_file = "a peer strategy config",
     .needs = LineOfSightDepth,
     .make = [](const ConfigFile& f) { return Frontier(false, GimbalAim::kHeading, f); },
     .inspects = true},
    {.name = "frontier-surface",
     .summary = "frontier with the gimbal aimed at the nearest mapped surface (the same flight)",
     .config_file = "a peer strategy config",
     .needs = LineOfSightDepth,
     .make = [](const ConfigFile& f) { return Frontier(false, GimbalAim::kSurface, f); },
     .inspects = true,
     .same_flight_as = "frontier"},
    {.name = "frontier-plus",
     .summary = "frontier with the lidar's range on the depth camera and unlimited comm",
     .config_file = "a peer strategy config",
     .needs = UnlimitedDepth,
     .make = [](const ConfigFile& f) { return Frontier(true, GimbalAim::kHeading, f); },
     .inspects = true},
    {.name = "frontier-plus-surface",
     .summary = "frontier-plus with the gimbal aimed at the nearest mapped surface (the same flight)",
     .config_file = "a peer strategy config",
     .needs = UnlimitedDepth,
     .make = [](const ConfigFile& f) { return Frontier(true, GimbalAim::kSurface, f); },
     .inspects = true,
     .same_flight_as = "frontier-plus"},
    {.name = "racer-plus",
     .summary = "RACER-like: frontier-plus with the space split into cells the drones trade",
     .config_file = "a peer strategy config",
     .needs = UnlimitedDepth,
     .make = [](const ConfigFile& f) { return peers::MakeRacerFactory(GimbalAim::kHeading, f); },
     .inspects = true},
    {.name = "racer-plus-surface",
     .summary = "racer-plus with the gimbal aimed at the nearest mapped surface (the same flight)",
     .config_file = "a peer strategy config",
     .needs = UnlimitedDepth,
     .make = [](const ConfigFile& f) { return peers::MakeRacerFactory(GimbalAim::kSurface, f); },
     .inspects = true,
     .same_flight_as = "racer-plus"},
    {.name = "coverage",
     .summary = "map from outside, then every drone tours a set cover of views of the mapped surface",
     .config_file = "a coverage strategy config",
     .needs = Nothing,
     .make = coverage::MakeCoverageFactory,
     .inspects = true},
    {.name = "cyclops",
     .summary =
         "the CDC 2023 CARIC winner (clean-room): map once along a fixed route, then tour the faces of a 6 m lattice",
     .config_file = "a cyclops strategy config",
     .needs = Nothing,
     .make = cyclops::MakeCyclopsFactory,
     .inspects = true},
};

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
  if (config_file && row->config_file == nullptr)
    return Error{"strategy '" + strategy + "' takes no --strategy-config"};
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

}  // namespace si::strategies
