#pragma once
// For experiments run over several scenarios (random structures): each curve's score as a share of the
// points per scenario (mean over its seeds), its mean and spread over the scenarios, and claims with
// the share of scenarios where they hold (structures.md). A claim compares two curves of one
// experiment: the same strategy with a fleet of one vehicle more ("each vehicle adds score"), or two
// strategies with the same fleet.

#include <string>
#include <vector>

#include "bench/trial_result.h"

namespace si::bench {

struct Spread {
  std::string experiment;
  std::string strategy;
  std::string fleet;
  int scenarios = 0;        // with a result
  double mean_pct = 0.0;    // of the points, mean over the scenarios
  double sd_pct = 0.0;      // sample standard deviation over them
  double min_pct = 0.0;
  double median_pct = 0.0;
  double max_pct = 0.0;
  std::string worst_scenario;
};

struct Claim {
  std::string experiment;
  std::string better;  // "caric 2E3P" or "coverage"
  std::string worse;
  int holds = 0;       // scenarios where `better` scored more
  int ties = 0;        // scored the same
  int compared = 0;    // scenarios where both have a result
};

// One spread per (experiment, strategy, fleet) of the experiments with two or more scenarios.
std::vector<Spread> Spreads(const std::vector<TrialOutcome>& outcomes);
// For the same experiments: for each strategy every fleet against the fleets with one vehicle fewer,
// and for each fleet every pair of strategies (the better named first: the one winning more scenarios).
std::vector<Claim> Claims(const std::vector<TrialOutcome>& outcomes);
std::string StructuresMarkdown(const std::vector<Spread>& spreads, const std::vector<Claim>& claims);

}  // namespace si::bench
