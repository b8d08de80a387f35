#include "bench/safety.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "sim/result.h"

namespace si::bench {
namespace {

std::string Metres(double d) {
  return d < sim::kNearMissRange_m ? fmt::format("{:.2f}", d) : fmt::format(">= {:g}", sim::kNearMissRange_m);
}

}  // namespace

std::vector<SafetyRow> SafetyRows(const std::vector<TrialOutcome>& outcomes) {
  std::vector<SafetyRow> rows;
  for (const auto& o : outcomes) {
    auto it = std::find_if(rows.begin(), rows.end(), [&](const SafetyRow& r) { return r.strategy == o.trial.strategy; });
    if (it == rows.end()) {
      SafetyRow row;
      row.strategy = o.trial.strategy;
      row.min_structure_distance_m = sim::kNearMissRange_m;
      row.min_separation_m = sim::kNearMissRange_m;
      rows.push_back(row);
      it = rows.end() - 1;
    }
    SafetyRow& r = *it;
    if (o.status != TrialStatus::kOk) {
      ++r.failed;
      r.problem_trials.push_back(fmt::format("{}: {}: {}", o.trial.id, TrialStatusName(o.status), o.error));
      continue;
    }
    ++r.trials;
    r.vehicles += o.vehicles;
    r.structure_collisions += o.structure_collisions;
    r.gcs_collisions += o.gcs_collisions;
    r.vehicle_collisions += o.collisions - o.structure_collisions - o.gcs_collisions;
    r.survivors_moving += o.survivors_moving;
    r.never_left_spawn += o.never_left_spawn.size();
    if (!o.planner_errors.empty()) ++r.failed;
    std::vector<std::string> why;
    if (o.collisions > 0) why.push_back(fmt::format("{} collision events", o.collisions));
    if (o.survivors_moving > 0) why.push_back(fmt::format("{} survivors moving", o.survivors_moving));
    if (!o.never_left_spawn.empty())
      why.push_back("never left its spawn: " + fmt::format("{}", fmt::join(o.never_left_spawn, ", ")));
    for (const auto& e : o.planner_errors) why.push_back("planner error: " + e);
    if (!why.empty()) r.problem_trials.push_back(fmt::format("{}: {}", o.trial.id, fmt::join(why, "; ")));
    if (o.min_structure_distance_m < r.min_structure_distance_m) {
      r.min_structure_distance_m = o.min_structure_distance_m;
      r.closest_structure_trial = o.trial.id;
    }
    if (o.min_separation_m < r.min_separation_m) {
      r.min_separation_m = o.min_separation_m;
      r.closest_separation_trial = o.trial.id;
    }
  }
  return rows;
}

std::string SafetyMarkdown(const std::vector<SafetyRow>& rows) {
  std::string out =
      "| strategy | trials | vehicles | hit structure | hit vehicle | hit GCS | survivors moving at the end | "
      "never left their spawn | closest to structure [m] | closest two vehicles [m] |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    out += fmt::format("| {} | {}{} | {} | {} | {} | {} | {} | {} | {} | {} |\n", r.strategy, r.trials,
                       r.failed > 0 ? fmt::format(" ({} failed)", r.failed) : "", r.vehicles, r.structure_collisions,
                       r.vehicle_collisions, r.gcs_collisions, r.survivors_moving, r.never_left_spawn,
                       Metres(r.min_structure_distance_m), Metres(r.min_separation_m));
  }
  out += "\nDistances are from a body's centre (its cylinder: radius 0.63 m, half height 0.16 m on the CARIC vehicles), at 10 Hz while airborne.\n";
  out += "A trial counts as failed when it left no result or a planner threw (the vehicle then holds).\n";
  bool any = false;
  for (const auto& r : rows) {
    if (r.problem_trials.empty()) continue;
    if (!any) out += "\nTrials that miss the bar:\n\n";
    any = true;
    for (const auto& line : r.problem_trials) out += "- " + line + "\n";
  }
  for (const auto& r : rows) {
    if (r.closest_structure_trial.empty()) continue;
    out += fmt::format("\n{}: closest to the structure in {}", r.strategy, r.closest_structure_trial);
    if (!r.closest_separation_trial.empty()) out += fmt::format(", closest two vehicles in {}", r.closest_separation_trial);
  }
  return out + "\n";
}

bool SafetyBarMet(const std::vector<SafetyRow>& rows) {
  return std::all_of(rows.begin(), rows.end(), [](const SafetyRow& r) {
    return r.failed == 0 && r.structure_collisions + r.vehicle_collisions + r.gcs_collisions == 0 &&
           r.survivors_moving == 0 && r.never_left_spawn == 0;
  });
}

}  // namespace si::bench
