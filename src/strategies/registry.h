#pragma once
// The strategy table: every strategy a mission can fly, one row each — its name, a one-line summary,
// what it needs of the mission besides its planners (a depth camera, a comm rule), what its
// `--strategy-config` file is, and how it makes its planners. `run`, `strategy list` and the bench read
// it. A new strategy is a folder of its own (its planners, messages and config) plus one row here.
// The table is only read: rows are initialised by name (designated initialisers), in this order.

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "sim/depth_camera.h"
#include "sim/mission_config.h"  // CommMode
#include "sim/planner.h"

namespace si::strategies {

// What a strategy needs of the mission besides its planners: the peers carry a depth camera, and the
// "+" variants assume unlimited communication. `run` applies these and records them in its config.
struct StrategyNeeds {
  std::optional<sim::DepthCameraConfig> depth_camera;
  std::optional<sim::CommMode> comm;
};

struct StrategyRow {
  const char* name = nullptr;
  const char* summary = nullptr;
  const char* config_file = nullptr;  // what --strategy-config is for this strategy; null: it takes none
  StrategyNeeds (*needs)() = nullptr;
  // The planner factory; `config_file` is given only when the strategy takes one.
  Expected<sim::PlannerFactory> (*make)(const std::optional<std::filesystem::path>& config_file) = nullptr;
  // Whether it inspects the structure (maps it, photographs it, is scored on it): false for the demos
  // (hover, waypoints). The bench's whole-mission suites run the rows that do (bench/suite.h).
  bool inspects = false;
  // A row that flies exactly as another one (same setpoints, messages and collisions) and differs only
  // in where its capture camera looks: that row's name. Null: a flight of its own. Safety suites run
  // each flight once.
  const char* same_flight_as = nullptr;
};

std::span<const StrategyRow> Strategies();
const StrategyRow* FindStrategy(std::string_view name);
const std::vector<std::string>& StrategyNames();  // in table order

struct StrategySetup {
  sim::PlannerFactory factory;
  std::optional<sim::DepthCameraConfig> depth_camera;
  std::optional<sim::CommMode> comm;
};

// The factory and the needs of `strategy`. Errors: an unknown name (listing the known ones), a config
// file for a strategy that takes none, and the config file's own errors (naming the file).
Expected<StrategySetup> MakeStrategy(const std::string& strategy,
                                     const std::optional<std::filesystem::path>& config_file);

// The factory alone, for strategies that need nothing of the mission (the others are an error: their
// planners would run without their sensors or their comm model).
Expected<sim::PlannerFactory> MakePlannerFactory(const std::string& strategy,
                                                 const std::optional<std::filesystem::path>& config_file);

}  // namespace si::strategies
