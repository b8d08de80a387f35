#pragma once
// `racer-plus`: RACER-like multi-vehicle exploration. The boxes' volume is cut into ~5 m cells
// (racer_cells.h), split among the vehicles from the roster alone, and re-balanced pairwise: every
// rebalance period a vehicle takes its next higher-index partner in turn, splits their joint cells by
// BalancePair and broadcasts the new claims. Each vehicle explores the frontier clusters in its own cells
// as `frontier` does (and helps elsewhere when its cells have none).

#include <memory>
#include <optional>
#include <string>

#include "peers/frontier_explorer.h"
#include "peers/racer_cells.h"

namespace si::peers {

struct RacerPlannerConfig {
  FrontierPlannerConfig explorer = FuelPlusConfig();
  RacerCellsConfig cells;
};

class RacerPlanner final : public sim::Planner {
 public:
  RacerPlanner(const RacerPlannerConfig& config, std::string name);
  sim::PlannerOutput Tick(const sim::Observation& obs) override;

 private:
  void Start(const sim::Observation& obs);
  void Rebalance(const sim::Observation& obs, std::vector<sim::Message>& outbox);

  RacerPlannerConfig config_;
  FrontierExplorer explorer_;
  std::vector<std::string> vehicles_;  // roster order, without the GCS
  int self_ = -1;
  std::unique_ptr<CellGrid> cells_;
  Ownership ownership_;
  double next_rebalance_s_ = 0.0;
  std::size_t rebalances_ = 0;
};

}  // namespace si::peers
