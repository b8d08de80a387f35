#pragma once
// The bench's outputs from the trials' outcomes, all in matrix order: trials.jsonl (one result object
// per trial), summary.csv (one row per trial), per experiment score_vs_time_<experiment>.svg (one curve
// per strategy, or per fleet when the experiment varies only the fleet; mean over seeds) and, when it
// has several fleets, final_score_by_fleet_<experiment>.svg; comparison.md (per curve: final score,
// time to 50% and 80% of the experiment's best final score); safety.md (bench/safety.h) and
// structures.md (bench/structures.h).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bench/trial_result.h"

namespace si::bench {

struct Curve {
  std::string experiment;
  std::string label;
  int trials = 0;
  double final_score = 0.0;  // mean over its trials
  double max_score = 0.0;
  std::optional<double> t50_s;  // first time the mean reaches 50% of the experiment's best final score
  std::optional<double> t80_s;
  std::vector<std::pair<double, double>> mean_timeline;
};

// One curve per strategy (or fleet) and experiment, in matrix order of first appearance.
std::vector<Curve> Curves(const std::vector<TrialOutcome>& outcomes);
// First time `timeline` reaches `level`.
std::optional<double> TimeToReach(const std::vector<std::pair<double, double>>& timeline, double level);

std::string SummaryCsv(const std::vector<TrialOutcome>& outcomes);
std::string ComparisonMarkdown(const std::vector<Curve>& curves);

// Writes every output file atomically into `out_dir`.
Status WriteReport(const std::vector<TrialOutcome>& outcomes, const std::filesystem::path& out_dir);

}  // namespace si::bench
