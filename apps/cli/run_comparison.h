#pragma once
// Two runs of one scenario side by side: per vehicle (matched by name), the interest points only one
// of them detected (in all and per box), both score curves. A pure function of two loaded run folders;
// compare_text.h and compare_html.h write it out.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "run_facts.h"
#include "run_folder.h"

namespace si::cli {

// One run's identity and totals.
struct RunSummary {
  std::string path;
  std::string strategy;
  std::string fleet;
  std::uint64_t seed = 0;
  std::string comm_mode;
  double time_limit_s = 0.0;
  double score = 0.0;
  std::size_t points_detected = 0;                  // from its replay: GCS records > 0 at the end
  std::vector<std::pair<double, double>> timeline;  // (mission time s, GCS score), 1 Hz
};

// A vehicle name of either run; empty on the side of the run that has no vehicle of that name.
struct VehiclePair {
  std::string name;
  std::optional<VehicleFacts> a;
  std::optional<VehicleFacts> b;
};

// Interest points detected by one run and not the other, in one box (-1: in no box).
struct BoxPoints {
  int box = -1;
  std::size_t points = 0;  // interest points in it
  std::size_t only_a = 0;
  std::size_t only_b = 0;
  bool operator==(const BoxPoints&) const = default;
};

struct Comparison {
  std::string scenario;
  double max_score = 0.0;  // the number of interest points
  RunSummary a;
  RunSummary b;
  std::vector<VehiclePair> vehicles;  // A's order, then those only in B in B's order
  std::size_t detected_by_both = 0;
  std::size_t only_a = 0;
  std::size_t only_b = 0;
  std::vector<BoxPoints> boxes;    // every box in order, then the points in no box if there are any
  bool modes_recorded = false;     // either replay carries planner statuses
  std::vector<std::string> notes;  // what differs in the set-up besides the strategy (time limit, fleet, ...)
};

// The error when the two runs fly different scenarios (another name, other interest points or boxes):
// such runs are refused, not compared.
Expected<Comparison> CompareRuns(const RunFolder& a, const RunFolder& b);

}  // namespace si::cli
