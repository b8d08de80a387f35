#pragma once
// A benchmark suite: experiments, each a scenario with fleets x strategies, expanded with seeds into the
// trial matrix (scenario x fleet x strategy x seed) in a fixed order. Built-in suites `paper` and
// `quick`, or a strict YAML file:
//
//   name: my-suite
//   seeds: 1                      # optional; --seeds overrides
//   experiments:
//     - name: single-uav          # letters, digits, '-' and '_'
//       scenario: towers          # a built-in name, a CARIC name (with --caric) or a scenario file
//       single_box: true          # optional (run --single-box)
//       time_limit_s: 900         # optional; 0 or absent: the scenario's own limit
//       fleets: [1E0P]            # optional; absent: the scenario's own vehicles
//       strategies: [caric, frontier]

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"

namespace si::bench {

struct Experiment {
  std::string name;
  std::string scenario = "towers";
  bool single_box = false;
  double time_limit_s = 0.0;
  std::vector<std::string> fleets;  // "" = the scenario's vehicles
  std::vector<std::string> strategies;
};

struct Suite {
  std::string name;
  int seeds = 1;
  std::vector<Experiment> experiments;
};

struct Trial {
  std::size_t index = 0;
  std::string id;  // unique, file-name safe: "003-multi-towers-2E3P-caric-s0"
  std::string experiment;
  std::string scenario;
  bool single_box = false;
  std::string fleet;
  std::string strategy;
  std::uint64_t seed = 0;
  double time_limit_s = 0.0;
};

const std::vector<std::string>& BuiltinSuiteNames();
// A built-in name, else a YAML file; errors name the file and line.
Expected<Suite> LoadSuite(const std::string& name_or_file);
Expected<Suite> LoadSuiteFile(const std::filesystem::path& file);
// Checks names, fleets and strategies.
Status ValidateSuite(const Suite& suite, const std::string& source);

// For `--caric DIR`: the built-in scenarios replaced by the CARIC ones they stand for (towers -> mbs,
// cranes -> crane, hangar -> hangar); other names (files, CARIC names) are kept.
Suite WithCaricScenarios(Suite suite);

// Matrix order: experiments, then fleets, then strategies, then seeds. seeds <= 0: the suite's.
std::vector<Trial> ExpandTrials(const Suite& suite, int seeds);

// The per-trial command after the program: `run --json --quiet ... --result-file FILE`. The local
// runner, the Slurm script and the GNU parallel list all run exactly this.
std::vector<std::string> TrialArguments(const Trial& trial, const std::string& caric_dir,
                                        const std::filesystem::path& result_file);
std::string ShellQuote(const std::string& word);

}  // namespace si::bench
