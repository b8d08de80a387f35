#include "scenario/builtin/builtin.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "scenario/builtin/solids.h"

namespace si {
namespace {

// Below this spacing the point sets grow into the millions (towers: ~2 million at 0.1 m).
constexpr double kMinPointSpacing_m = 0.1;

std::string NameList() {
  std::string list;
  for (const auto& name : BuiltinScenarioNames()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

}  // namespace

const std::vector<std::string>& BuiltinScenarioNames() {
  static const std::vector<std::string> names = {"towers", "cranes", "hangar", "towers-dense"};
  return names;
}

bool IsBuiltinScenario(const std::string& name) {
  const auto& names = BuiltinScenarioNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

Expected<ScenarioSpec> MakeBuiltinScenario(const std::string& name, const BuiltinOptions& options) {
  const double spacing = options.point_spacing_m;
  if (!std::isfinite(spacing) || spacing < 0.0 || (spacing > 0.0 && spacing < kMinPointSpacing_m)) {
    std::ostringstream s;
    s << "built-in scenario '" << name << "': point spacing must be 0 (the scenario's default) or a finite number "
      << ">= " << kMinPointSpacing_m << " m, got " << spacing;
    return Error{s.str()};
  }
  if (name == "towers") return builtin::MakeTowersScenario(spacing);
  if (name == "cranes") return builtin::MakeCranesScenario(spacing);
  if (name == "hangar") return builtin::MakeHangarScenario(spacing);
  if (name == "towers-dense") return builtin::MakeTowersDenseScenario(spacing);
  return Error{"unknown built-in scenario '" + name + "'; valid names: " + NameList()};
}

}  // namespace si
