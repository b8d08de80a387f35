#pragma once
// The bench's safety table (safety.md): per strategy over all its trials, the collisions by kind, the
// closest any vehicle came to the structure and to another vehicle, the survivors that ended neither
// home nor holding still, the vehicles that never left their spawn and the trials whose planner threw.
// The bar: no collision, no survivor moving, every vehicle away from its spawn, no planner error, no trial
// without a result.

#include <string>
#include <vector>

#include "bench/trial_result.h"

namespace si::bench {

struct SafetyRow {
  std::string strategy;
  int trials = 0;  // with a result
  int failed = 0;  // without one (failed or missing), or with a planner that threw
  std::size_t vehicles = 0;
  std::size_t never_left_spawn = 0;  // vehicles that stayed on the ground the whole mission
  std::size_t structure_collisions = 0;
  std::size_t vehicle_collisions = 0;  // vehicles lost to another vehicle
  std::size_t gcs_collisions = 0;
  std::size_t survivors_moving = 0;
  double min_structure_distance_m = 0.0;
  std::string closest_structure_trial;  // where that was
  double min_separation_m = 0.0;
  std::string closest_separation_trial;
  // "id: why" of every trial that misses the bar: a collision, a survivor moving, a vehicle that never
  // left the ground, a planner error, no result.
  std::vector<std::string> problem_trials;
};

// One row per strategy, in order of first appearance.
std::vector<SafetyRow> SafetyRows(const std::vector<TrialOutcome>& outcomes);
// The table and, below it, the trials that miss the bar and why.
std::string SafetyMarkdown(const std::vector<SafetyRow>& rows);
// True when no trial failed, nothing collided, every vehicle left the ground and every survivor ended
// home or still.
bool SafetyBarMet(const std::vector<SafetyRow>& rows);

}  // namespace si::bench
