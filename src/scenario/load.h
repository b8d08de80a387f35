#pragma once
// One entry point for every way a user names a scenario: a built-in name (towers, cranes, hangar), a
// CARIC name (mbs, hangar, crane) together with a caric_mission checkout, or a scenario YAML file.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "core/error.h"
#include "scenario/scenario.h"

namespace si {

constexpr const char* kDefaultScenario = "towers";

// With `caric_dir`, the CARIC names load from that checkout (CARIC's `hangar` wins over the built-in
// one); every other name loads as it does without it (bench suites mix CARIC sites, built-ins and
// files). Built-in names are generated, and anything else is read as a YAML file.
Expected<ScenarioSpec> LoadScenarioSpec(const std::string& name_or_file,
                                        const std::optional<std::filesystem::path>& caric_dir);
Expected<std::shared_ptr<const Scenario>> LoadScenario(const std::string& name_or_file,
                                                       const std::optional<std::filesystem::path>& caric_dir);

}  // namespace si
