#pragma once
// The tables of a comparison as cells of text, written out by compare_text.h (aligned columns) and
// compare_html.h (<table>), so that both show the same numbers in the same form.

#include <string>
#include <vector>

#include "run_comparison.h"

namespace si::cli {

struct Table {
  std::string id;  // the HTML table's id
  std::vector<std::string> header;
  std::vector<bool> left;  // per column: left-aligned (text); else right-aligned (numbers)
  std::vector<std::vector<std::string>> rows;
};

// A, B and B - A: strategy, fleet, seed, time limit, score, share, points detected, only by this run.
Table RunsTable(const Comparison& c);
// Both GCS scores at ten times evenly spaced up to the longer time limit.
Table ScoreAtTable(const Comparison& c);
// Per box (and the points in no box): its points, those only A detected, those only B detected.
Table BoxPointsTable(const Comparison& c);
// Per vehicle, a row for A, one for B and one for B - A (when in both): role, alive, distance, own score,
// messages and kB sent, time linked to the GCS, the boxes entered with their first entry times.
Table VehiclesTable(const Comparison& c);
// Per vehicle and run, the time spent in each planner mode (run_facts.h: ModeOf).
Table ModesTable(const Comparison& c);

}  // namespace si::cli
