#pragma once
// The options every command that flies a mission takes, with one wording (run, ros).

#include <CLI/CLI.hpp>
#include <string>

namespace si::cli {

// --scenario, --caric and --fleet.
inline void AddScenarioOptions(CLI::App* command, std::string& scenario, std::string& caric_dir, std::string& fleet) {
  command->add_option("--scenario", scenario, "built-in name, CARIC name with --caric, or a scenario YAML file")
      ->capture_default_str();
  command->add_option("--caric", caric_dir, "a caric_mission checkout")->check(CLI::ExistingDirectory);
  command->add_option("--fleet", fleet, "aEbP, e.g. 2E3P (default: the scenario's vehicles)");
}

// --time-limit.
inline void AddTimeLimitOption(CLI::App* command, double& time_limit_s) {
  command->add_option("--time-limit", time_limit_s, "mission time limit in s (default: the scenario's)")
      ->check(CLI::Range(1e-3, 1e6));
}

}  // namespace si::cli
