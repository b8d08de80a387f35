#include "scenario/builtin/builtin.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <sstream>

#include "scenario/builtin/solids.h"

namespace si {
namespace {

// Below this spacing the point sets grow towards the millions (towers: ~2 million at 0.1 m, ~80 k at
// 0.5 m), and so do the scenario's build time and the scorer's work per photo.
constexpr double kMinPointSpacing_m = 0.5;

constexpr const char* kRandomPrefix = "random:";

std::string NameList() {
  std::string list;
  for (const auto& name : BuiltinScenarioNames()) list += (list.empty() ? "" : ", ") + name;
  return list + ", random:<seed>";
}

bool IsRandomName(const std::string& name) { return name.rfind(kRandomPrefix, 0) == 0; }

// The seed of `random:<seed>`: 1 to 20 decimal digits that fit 64 bits.
std::optional<std::uint64_t> RandomSeed(const std::string& name) {
  const std::string digits = name.substr(std::string(kRandomPrefix).size());
  if (digits.empty() || digits.size() > 20) return std::nullopt;
  std::uint64_t seed = 0;
  for (const char ch : digits) {
    if (ch < '0' || ch > '9') return std::nullopt;
    const auto digit = static_cast<std::uint64_t>(ch - '0');
    if (seed > (UINT64_MAX - digit) / 10) return std::nullopt;
    seed = seed * 10 + digit;
  }
  return seed;
}

}  // namespace

const std::vector<std::string>& BuiltinScenarioNames() {
  static const std::vector<std::string> names = {"towers", "cranes", "hangar", "towers-dense"};
  return names;
}

bool IsBuiltinScenario(const std::string& name) {
  const auto& names = BuiltinScenarioNames();
  return std::find(names.begin(), names.end(), name) != names.end() || IsRandomName(name);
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
  if (IsRandomName(name)) {
    const std::optional<std::uint64_t> seed = RandomSeed(name);
    if (!seed) return Error{"built-in scenario '" + name + "': the seed after 'random:' must be a whole number from 0 to 18446744073709551615"};
    return builtin::MakeRandomScenario(*seed, spacing);
  }
  return Error{"unknown built-in scenario '" + name + "'; valid names: " + NameList()};
}

}  // namespace si
