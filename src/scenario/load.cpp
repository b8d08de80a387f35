#include "scenario/load.h"

#include <algorithm>

#include "scenario/builtin/builtin.h"
#include "scenario/caric/caric_scenario.h"
#include "scenario/scenario_yaml.h"

namespace si {
namespace {

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

Expected<ScenarioSpec> LoadScenarioSpec(const std::string& name_or_file,
                                        const std::optional<std::filesystem::path>& caric_dir) {
  if (name_or_file.empty()) return Error{"scenario: the name is empty"};
  const bool is_caric_name = Contains(CaricScenarioNames(), name_or_file);
  if (caric_dir && is_caric_name) return LoadCaricScenario(*caric_dir, name_or_file);
  if (IsBuiltinScenario(name_or_file)) return MakeBuiltinScenario(name_or_file);
  std::error_code ec;
  if (std::filesystem::exists(name_or_file, ec)) return LoadScenarioYaml(name_or_file);
  if (is_caric_name) {
    return Error{"scenario '" + name_or_file +
                 "' is a CARIC scenario: give the caric_mission checkout with --caric DIR"};
  }
  return Error{"scenario '" + name_or_file + "': not a built-in scenario (" + JoinNames(BuiltinScenarioNames()) +
               ") and no such file"};
}

Expected<std::shared_ptr<const Scenario>> LoadScenario(const std::string& name_or_file,
                                                       const std::optional<std::filesystem::path>& caric_dir) {
  auto spec = LoadScenarioSpec(name_or_file, caric_dir);
  if (!spec) return spec.error();
  return Scenario::Build(std::move(*spec));
}

}  // namespace si
