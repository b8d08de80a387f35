#include "bench/suite.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <functional>
#include <optional>
#include <set>

#include "core/strict_yaml.h"
#include "scenario/builtin/builtin.h"
#include "scenario/caric/caric_scenario.h"
#include "sim/fleet.h"
#include "strategies/registry.h"

namespace si::bench {
namespace {

Suite PaperSuite() {
  Suite s;
  s.name = "paper";
  // The paper's figures: 900 s missions on mbs (here `towers`), with the peers (gimbal along the heading
  // and at the nearest surface), `coverage` and the CDC 2023 winner `cyclops` beside `caric` (cyclops
  // needs explorers and photographers: not in single-uav).
  s.experiments = {
      {"single-uav", {"towers"}, true, 900.0, {"1E0P"},
       {"caric", "frontier", "frontier-surface", "frontier-plus", "frontier-plus-surface", "coverage"}},
      {"multi-uav", {"towers"}, false, 900.0, {"2E3P"},
       {"caric", "racer-plus", "racer-plus-surface", "frontier-plus", "frontier-plus-surface", "coverage", "cyclops"}},
      {"ablation", {"towers"}, false, 900.0, {"1E0P", "1E1P", "1E2P", "2E1P", "2E2P", "2E3P"},
       {"caric", "coverage", "cyclops"}},
      {"cranes", {"cranes"}, false, 0.0, {""}, {"caric", "racer-plus", "racer-plus-surface", "coverage", "cyclops"}},
      {"hangar", {"hangar"}, false, 0.0, {""}, {"caric", "racer-plus", "racer-plus-surface", "coverage", "cyclops"}},
  };
  return s;
}

std::vector<std::string> RandomScenarios(int first, int last) {
  std::vector<std::string> out;
  for (int seed = first; seed <= last; ++seed) out.push_back("random:" + std::to_string(seed));
  return out;
}

constexpr int kRandomStructures = 30;
constexpr double kRandomLimit_s = 300.0;

// Issue 14: every inspection strategy on structures nobody tuned for (2E3P, 300 s) and on the built-ins at
// their own limits and fleets; the bar is no collision and every survivor home or holding still.
Suite SafetySuite() {
  Suite s;
  s.name = "safety";
  const std::vector<std::string> all = InspectionStrategies();
  s.experiments = {
      {"random", RandomScenarios(1, kRandomStructures), false, kRandomLimit_s, {"2E3P"}, all},
      {"towers", {"towers"}, false, 0.0, {""}, all},
      {"cranes", {"cranes"}, false, 0.0, {""}, all},
      {"hangar", {"hangar"}, false, 0.0, {""}, all},
  };
  return s;
}

// The paper's ablation fleets and its peer comparison over random structures, so that a claim ("each
// vehicle adds score", "A beats B") is reported with the share of structures where it holds.
// Its first experiment is the safety suite's first, to the trial ids: a structures run may start from
// the safety run's trials (copied into its trials/ folder, they are skipped as done).
Suite StructuresSuite() {
  Suite s;
  s.name = "structures";
  s.experiments = {
      {"random", RandomScenarios(1, kRandomStructures), false, kRandomLimit_s, {"2E3P"}, InspectionStrategies()},
      {"ablation", RandomScenarios(1, kRandomStructures), false, kRandomLimit_s,
       {"1E0P", "1E1P", "1E2P", "2E1P", "2E2P", "2E3P"}, {"caric", "coverage", "cyclops"}},
  };
  return s;
}

// Issue 25: every inspection strategy on the public CARIC sites (bench --suite caric --caric DIR), 2E3P:
// mbs for 852.585 s (the mission the CARIC baseline's published 812.354 was scored in; the public launch
// file gives 1800 s) and crane at 180 s (its own limit) and 600 s.
constexpr double kMbsLimit_s = 852.585;
Suite CaricSuite() {
  Suite s;
  s.name = "caric";
  const std::vector<std::string> all = InspectionStrategies();
  s.experiments = {
      {"mbs", {"mbs"}, false, kMbsLimit_s, {"2E3P"}, all},
      {"crane-180", {"crane"}, false, 180.0, {"2E3P"}, all},
      {"crane-600", {"crane"}, false, 600.0, {"2E3P"}, all},
  };
  return s;
}

Suite QuickSuite() {
  Suite s;
  s.name = "quick";
  s.experiments = {
      {"single-uav", {"towers"}, true, 40.0, {"1E0P"}, {"caric", "frontier", "frontier-plus"}},
      {"multi-uav", {"towers"}, false, 40.0, {"2E3P"}, {"caric", "racer-plus"}},
      {"ablation", {"towers"}, false, 40.0, {"1E0P", "1E1P"}, {"caric"}},
  };
  return s;
}

bool SafeName(const std::string& name) {
  return !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
  });
}

std::string FileSafe(std::string text) {
  for (char& c : text) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
    if (!ok) c = '_';
  }
  return text;
}

std::vector<std::string> StringList(StrictYamlMap& map, const std::string& key, bool required) {
  YAML::Node node = required ? map.Required(key) : map.Optional(key);
  std::vector<std::string> out;
  if (!node) return out;
  if (!node.IsSequence() || node.size() == 0)
    throw map.Fail(node, "key '" + map.Join(key) + "': expected a non-empty list");
  for (const auto& item : node) {
    if (!item.IsScalar()) throw map.Fail(item, "key '" + map.Join(key) + "': expected names");
    out.push_back(item.Scalar());
  }
  return out;
}

}  // namespace

const std::vector<std::string>& BuiltinSuiteNames() {
  static const std::vector<std::string> names = {"paper", "quick", "safety", "structures", "caric"};
  return names;
}

std::vector<std::string> InspectionStrategies() {
  std::vector<std::string> out;
  for (const auto& row : strategies::Strategies()) {
    if (row.inspects && row.same_flight_as == nullptr) out.emplace_back(row.name);
  }
  return out;
}

Expected<std::vector<std::string>> ExpandScenarioRange(const std::string& name) {
  const std::string prefix = "random:";
  const auto dots = name.find("..");
  if (name.rfind(prefix, 0) != 0 || dots == std::string::npos) return std::vector<std::string>{name};
  const auto whole = [](const std::string& text) -> std::optional<int> {
    if (text.empty() || text.size() > 9 || !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return std::nullopt;
    return std::stoi(text);
  };
  const auto first = whole(name.substr(prefix.size(), dots - prefix.size()));
  const auto last = whole(name.substr(dots + 2));
  if (!first || !last || *last < *first || *last - *first >= 1000) {
    return Error{"scenario range '" + name + "': expected random:A..B with whole numbers A <= B, at most 1000 seeds"};
  }
  return RandomScenarios(*first, *last);
}

Status ValidateSuite(const Suite& suite, const std::string& source) {
  if (!SafeName(suite.name)) return Error{source + ": suite name '" + suite.name + "' must be letters, digits, - or _"};
  if (suite.seeds < 1 || suite.seeds > 1000) return Error{source + ": seeds must be 1..1000"};
  if (suite.experiments.empty()) return Error{source + ": no experiments"};
  std::set<std::string> names;
  for (const auto& e : suite.experiments) {
    const std::string where = source + ": experiment '" + e.name + "'";
    if (!SafeName(e.name)) return Error{where + ": the name must be letters, digits, - or _"};
    if (!names.insert(e.name).second) return Error{where + ": the name is used twice"};
    if (e.scenarios.empty()) return Error{where + ": no scenario"};
    for (const auto& scenario : e.scenarios) {
      if (scenario.empty()) return Error{where + ": empty scenario"};
    }
    if (!(e.time_limit_s >= 0.0 && e.time_limit_s <= 1e6)) return Error{where + ": time_limit_s must be in [0, 1e6]"};
    if (e.fleets.empty() || e.strategies.empty()) return Error{where + ": needs fleets and strategies"};
    for (const auto& f : e.fleets) {
      if (f.empty()) continue;
      if (auto parsed = sim::ParseFleet(f); !parsed)
        return Error{where + ": fleet '" + f + "': " + parsed.error().message};
    }
    for (const auto& s : e.strategies) {
      const auto& known = strategies::StrategyNames();
      if (std::find(known.begin(), known.end(), s) == known.end()) {
        return Error{where + ": unknown strategy '" + s + "'"};
      }
    }
  }
  return Ok{};
}

namespace {

Expected<Suite> ReadSuite(const std::function<YAML::Node()>& load, const std::string& file) {
  auto suite = Capture([&]() -> Suite {
    const YAML::Node root = load();
    StrictYamlMap top(root, file, "");
    Suite s;
    s.name = top.String("name", true, "");
    const double seeds = top.Number("seeds", false, 1.0);
    if (seeds != static_cast<double>(static_cast<int>(seeds)) || seeds < 1 || seeds > 1000) {
      throw top.Fail(top.Required("seeds"), "key 'seeds': expected a whole number 1..1000");
    }
    s.seeds = static_cast<int>(seeds);
    const YAML::Node list = top.Required("experiments");
    ForEachYamlItem(top, list, "experiments", [&](StrictYamlMap& item, std::size_t) {
      Experiment e;
      e.name = item.String("name", true, "");
      const bool one = static_cast<bool>(item.Optional("scenario"));
      const bool many = static_cast<bool>(item.Optional("scenarios"));
      if (one == many) {
        throw item.Fail(item.node(), "experiment '" + e.name + "': give either 'scenario' or 'scenarios'");
      }
      e.scenarios.clear();
      const std::vector<std::string> names =
          one ? std::vector<std::string>{item.String("scenario", true, "")} : StringList(item, "scenarios", true);
      for (const auto& name : names) {
        auto expanded = ExpandScenarioRange(name);
        if (!expanded) throw item.Fail(one ? item.Required("scenario") : item.Required("scenarios"), expanded.error().message);
        e.scenarios.insert(e.scenarios.end(), expanded->begin(), expanded->end());
      }
      e.single_box = item.Bool("single_box", false);
      e.time_limit_s = item.Number("time_limit_s", false, 0.0);
      e.fleets = StringList(item, "fleets", false);
      if (e.fleets.empty()) e.fleets = {""};
      e.strategies = StringList(item, "strategies", true);
      if (!(e.time_limit_s >= 0 && e.time_limit_s <= 1e6)) {
        throw item.Fail(item.Required("time_limit_s"), "key '" + item.Join("time_limit_s") + "': expected 0..1e6 s");
      }
      s.experiments.push_back(std::move(e));
    });
    top.Finish();
    return s;
  });
  if (!suite) return suite.error();
  if (auto valid = ValidateSuite(*suite, file); !valid) return valid.error();
  return suite;
}

}  // namespace

Expected<Suite> LoadSuiteFile(const std::filesystem::path& file) {
  return ReadSuite([&] { return LoadYamlFile(file.string()); }, file.string());
}

Expected<Suite> ParseSuite(const std::string& yaml_text, const std::string& file_name) {
  return ReadSuite([&] { return ParseYamlText(yaml_text, file_name); }, file_name);
}

Expected<Suite> LoadSuite(const std::string& name_or_file) {
  if (name_or_file == "paper") return PaperSuite();
  if (name_or_file == "quick") return QuickSuite();
  if (name_or_file == "safety") return SafetySuite();
  if (name_or_file == "structures") return StructuresSuite();
  if (name_or_file == "caric") return CaricSuite();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(name_or_file, ec)) {
    return Error{"suite '" + name_or_file + "' is neither a built-in suite (" +
                 fmt::format("{}", fmt::join(BuiltinSuiteNames(), ", ")) + ") nor a file"};
  }
  return LoadSuiteFile(name_or_file);
}

Suite WithCaricScenarios(Suite suite) {
  if (!CaricScenariosOf(suite).empty()) return suite;  // it names its CARIC sites itself
  for (auto& e : suite.experiments) {
    for (auto& scenario : e.scenarios) {
      if (scenario == "towers") scenario = "mbs";
      if (scenario == "cranes") scenario = "crane";
    }
  }
  return suite;
}

std::vector<std::string> CaricScenariosOf(const Suite& suite) {
  std::vector<std::string> out;
  const auto& caric = CaricScenarioNames();
  for (const auto& e : suite.experiments) {
    for (const auto& scenario : e.scenarios) {
      const bool caric_only =
          std::find(caric.begin(), caric.end(), scenario) != caric.end() && !IsBuiltinScenario(scenario);
      if (caric_only && std::find(out.begin(), out.end(), scenario) == out.end()) out.push_back(scenario);
    }
  }
  return out;
}

std::vector<Trial> ExpandTrials(const Suite& suite, int seeds) {
  const int n_seeds = seeds > 0 ? seeds : suite.seeds;
  std::vector<Trial> trials;
  for (const auto& e : suite.experiments) {
    for (const auto& scenario : e.scenarios) {
      for (const auto& fleet : e.fleets) {
        for (const auto& strategy : e.strategies) {
          for (int seed = 0; seed < n_seeds; ++seed) {
            Trial t;
            t.index = trials.size();
            t.experiment = e.name;
            t.scenario = scenario;
            t.single_box = e.single_box;
            t.fleet = fleet;
            t.strategy = strategy;
            t.seed = static_cast<std::uint64_t>(seed);
            t.time_limit_s = e.time_limit_s;
            const std::string scenario_tag = FileSafe(std::filesystem::path(scenario).stem().string());
            t.id = fmt::format("{:03d}-{}-{}-{}-{}-s{}", t.index, e.name, scenario_tag,
                               fleet.empty() ? "default" : fleet, strategy, seed);
            trials.push_back(std::move(t));
          }
        }
      }
    }
  }
  return trials;
}

std::vector<std::string> TrialArguments(const Trial& trial, const std::string& caric_dir,
                                        const std::filesystem::path& result_file) {
  std::vector<std::string> args = {"run", "--json", "--quiet", "--threads", "1", "--scenario", trial.scenario};
  if (!caric_dir.empty()) {
    args.push_back("--caric");
    args.push_back(caric_dir);
  }
  if (trial.single_box) args.push_back("--single-box");
  if (!trial.fleet.empty()) {
    args.push_back("--fleet");
    args.push_back(trial.fleet);
  }
  args.push_back("--strategy");
  args.push_back(trial.strategy);
  args.push_back("--seed");
  args.push_back(std::to_string(trial.seed));
  if (trial.time_limit_s > 0) {
    args.push_back("--time-limit");
    args.push_back(fmt::format("{:g}", trial.time_limit_s));
  }
  args.push_back("--result-file");
  args.push_back(result_file.string());
  return args;
}

std::string ShellQuote(const std::string& word) {
  const bool plain = !word.empty() && std::all_of(word.begin(), word.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           std::string_view("-_./=:,+").find(c) != std::string_view::npos;
  });
  if (plain) return word;
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace si::bench
