#pragma once
// The bench's safety table (safety.md): per strategy over all its trials, the collisions by kind, the
// closest any vehicle came to the structure and to another vehicle, and the survivors that ended neither
// home nor holding still. The `safety` suite's bar is no collision and no survivor moving.

#include <string>
#include <vector>

#include "bench/trial_result.h"

namespace si::bench {

struct SafetyRow {
  std::string strategy;
  int trials = 0;  // with a result
  int failed = 0;  // without one (failed or missing)
  std::size_t vehicles = 0;
  std::size_t structure_collisions = 0;
  std::size_t vehicle_collisions = 0;  // vehicles lost to another vehicle
  std::size_t gcs_collisions = 0;
  std::size_t survivors_moving = 0;
  double min_structure_distance_m = 0.0;
  std::string closest_structure_trial;  // where that was
  double min_separation_m = 0.0;
  std::string closest_separation_trial;
  std::vector<std::string> collision_trials;  // ids of the trials with a collision
};

// One row per strategy, in order of first appearance.
std::vector<SafetyRow> SafetyRows(const std::vector<TrialOutcome>& outcomes);
// The table and, below it, the trials with collisions or moving survivors.
std::string SafetyMarkdown(const std::vector<SafetyRow>& rows);
// True when no trial failed, nothing collided and every survivor ended home or still.
bool SafetyBarMet(const std::vector<SafetyRow>& rows);

}  // namespace si::bench
