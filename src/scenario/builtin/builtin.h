#pragma once
// The built-in scenarios, generated procedurally in code (deterministic, no data files):
// `towers` (the default, Marina Bay Sands-like), `cranes`, `hangar`, and `towers-dense` (`towers` with
// CARIC-size detailed geometry, for speed benchmarks), and `random:<seed>`, a structure drawn from the
// seed (random_structure.cpp; not in BuiltinScenarioNames, a family rather than a name).

#include <string>
#include <vector>

#include "core/error.h"
#include "scenario/scenario.h"

namespace si {

struct BuiltinOptions {
  // Spacing of the interest-point grid on the surfaces; 0 uses the scenario's own default, else >= 0.5.
  double point_spacing_m = 0.0;
};

const std::vector<std::string>& BuiltinScenarioNames();  // towers first: it is the default
bool IsBuiltinScenario(const std::string& name);
Expected<ScenarioSpec> MakeBuiltinScenario(const std::string& name, const BuiltinOptions& options = {});

}  // namespace si
