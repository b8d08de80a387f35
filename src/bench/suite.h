#pragma once
// A benchmark suite: experiments, each a scenario with fleets x strategies, expanded with seeds into the
// trial matrix (scenario x fleet x strategy x seed) in a fixed order. Built-in suites `paper`, `quick`,
// `safety` (every inspection strategy on 30 random structures and the built-ins: collisions, near misses,
// where the survivors end), `structures` (the ablation fleets and the peers on 30 random structures) and
// `caric` (every inspection strategy on the public CARIC sites mbs and crane: needs --caric DIR), or a
// strict YAML file:
//
//   name: my-suite
//   seeds: 1                      # optional; --seeds overrides
//   experiments:
//     - name: single-uav          # letters, digits, '-' and '_'
//       scenario: towers          # a built-in name, a CARIC name (with --caric) or a scenario file
//       # or scenarios: [towers, random:1..30]  (random:A..B: the seeds A to B, at most 1000)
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
  std::vector<std::string> scenarios = {"towers"};  // trials of an experiment are pooled over them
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
// The same from YAML text (`file_name` names it in errors).
Expected<Suite> ParseSuite(const std::string& yaml_text, const std::string& file_name);
// Checks names, fleets and strategies.
Status ValidateSuite(const Suite& suite, const std::string& source);

// For `--caric DIR` on a suite that names no CARIC scenario (paper, quick, a file of built-ins): the
// built-in scenarios replaced by the CARIC ones they stand for (towers -> mbs, cranes -> crane, hangar
// -> hangar); other names (files) are kept. A suite that names a CARIC scenario (caric, or a file that
// mixes them with built-ins) is returned as it is: its built-ins stay built-ins.
Suite WithCaricScenarios(Suite suite);
// The scenarios of the suite that exist only in a CARIC checkout (mbs, crane; not hangar, which is also
// a built-in), in order of first appearance: the ones that need --caric DIR.
std::vector<std::string> CaricScenariosOf(const Suite& suite);

// The strategies a whole-mission suite runs: the rows of the strategy table that inspect
// (StrategyRow::inspects: not the demos, waypoints and hover) without the rows that fly as another one
// does (StrategyRow::same_flight_as): one per flight, in table order.
std::vector<std::string> InspectionStrategies();
// random:A..B as the list random:A, ..., random:B; any other name as itself. Errors: a malformed range.
Expected<std::vector<std::string>> ExpandScenarioRange(const std::string& name);

// Matrix order: experiments, then scenarios, then fleets, then strategies, then seeds. seeds <= 0: the
// suite's.
std::vector<Trial> ExpandTrials(const Suite& suite, int seeds);

// The per-trial command after the program: `run --json --quiet ... --result-file FILE`. The local
// runner, the Slurm script and the GNU parallel list all run exactly this.
std::vector<std::string> TrialArguments(const Trial& trial, const std::string& caric_dir,
                                        const std::filesystem::path& result_file);
std::string ShellQuote(const std::string& word);

}  // namespace si::bench
