#include "bench/structures.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <tuple>

#include "sim/fleet.h"

namespace si::bench {
namespace {

using Key = std::tuple<std::string, std::string, std::string>;  // experiment, strategy, fleet

// Per (experiment, strategy, fleet): score % per scenario, mean over seeds; keys in first-appearance order.
struct Table {
  std::vector<Key> keys;
  std::map<Key, std::map<std::string, double>> pct;  // scenario -> %
  std::map<std::string, std::vector<std::string>> scenarios;  // experiment -> its scenarios in order
};

Table Collect(const std::vector<TrialOutcome>& outcomes) {
  Table t;
  std::map<Key, std::map<std::string, std::pair<double, int>>> sums;
  for (const auto& o : outcomes) {
    auto& list = t.scenarios[o.trial.experiment];
    if (std::find(list.begin(), list.end(), o.trial.scenario) == list.end()) list.push_back(o.trial.scenario);
    const Key key{o.trial.experiment, o.trial.strategy, o.trial.fleet};
    if (std::find(t.keys.begin(), t.keys.end(), key) == t.keys.end()) t.keys.push_back(key);
    if (o.status != TrialStatus::kOk || o.max_score <= 0) continue;
    auto& [sum, n] = sums[key][o.trial.scenario];
    sum += 100.0 * o.score / o.max_score;
    ++n;
  }
  for (const auto& [key, per] : sums) {
    for (const auto& [scenario, sn] : per) t.pct[key][scenario] = sn.first / sn.second;
  }
  std::erase_if(t.keys, [&](const Key& k) { return t.scenarios[std::get<0>(k)].size() < 2; });
  return t;
}

std::string Name(const Key& k, bool with_strategy, bool with_fleet) {
  const std::string fleet = std::get<2>(k).empty() ? "default fleet" : std::get<2>(k);
  if (with_strategy && with_fleet) return std::get<1>(k) + " " + fleet;
  return with_strategy ? std::get<1>(k) : fleet;
}

// True when fleet `big` is `small` with one vehicle more.
bool OneMore(const std::string& small, const std::string& big) {
  const auto a = sim::ParseFleet(small);
  const auto b = sim::ParseFleet(big);
  if (!a.ok() || !b.ok()) return false;
  const int de = b->explorers - a->explorers;
  const int dp = b->photographers - a->photographers;
  return de >= 0 && dp >= 0 && de + dp == 1;
}

}  // namespace

std::vector<Spread> Spreads(const std::vector<TrialOutcome>& outcomes) {
  const Table t = Collect(outcomes);
  std::vector<Spread> out;
  for (const auto& key : t.keys) {
    Spread s;
    std::tie(s.experiment, s.strategy, s.fleet) = key;
    std::vector<std::pair<double, std::string>> values;
    if (auto it = t.pct.find(key); it != t.pct.end()) {
      for (const auto& [scenario, pct] : it->second) values.emplace_back(pct, scenario);
    }
    s.scenarios = static_cast<int>(values.size());
    if (!values.empty()) {
      std::sort(values.begin(), values.end());
      double sum = 0.0;
      for (const auto& v : values) sum += v.first;
      s.mean_pct = sum / static_cast<double>(values.size());
      double ss = 0.0;
      for (const auto& v : values) ss += (v.first - s.mean_pct) * (v.first - s.mean_pct);
      s.sd_pct = values.size() > 1 ? std::sqrt(ss / static_cast<double>(values.size() - 1)) : 0.0;
      s.min_pct = values.front().first;
      s.max_pct = values.back().first;
      const std::size_t n = values.size();
      s.median_pct = n % 2 == 1 ? values[n / 2].first : 0.5 * (values[n / 2 - 1].first + values[n / 2].first);
      s.worst_scenario = values.front().second;
    }
    out.push_back(s);
  }
  return out;
}

std::vector<Claim> Claims(const std::vector<TrialOutcome>& outcomes) {
  const Table t = Collect(outcomes);
  std::map<std::string, std::set<std::string>> strategies, fleets;
  for (const auto& k : t.keys) {
    strategies[std::get<0>(k)].insert(std::get<1>(k));
    fleets[std::get<0>(k)].insert(std::get<2>(k));
  }
  const auto compare = [&](const Key& a, const Key& b) {
    Claim c;
    c.experiment = std::get<0>(a);
    int a_wins = 0;
    int b_wins = 0;
    const auto ia = t.pct.find(a);
    const auto ib = t.pct.find(b);
    if (ia != t.pct.end() && ib != t.pct.end()) {
      for (const auto& scenario : t.scenarios.at(c.experiment)) {
        const auto sa = ia->second.find(scenario);
        const auto sb = ib->second.find(scenario);
        if (sa == ia->second.end() || sb == ib->second.end()) continue;
        ++c.compared;
        a_wins += sa->second > sb->second ? 1 : 0;
        b_wins += sb->second > sa->second ? 1 : 0;
      }
    }
    c.ties = c.compared - a_wins - b_wins;
    return std::make_tuple(c, a_wins, b_wins);
  };
  std::vector<Claim> out;
  for (std::size_t i = 0; i < t.keys.size(); ++i) {
    for (std::size_t j = 0; j < t.keys.size(); ++j) {
      const Key& a = t.keys[i];
      const Key& b = t.keys[j];
      if (std::get<0>(a) != std::get<0>(b) || i == j) continue;
      const std::string& e = std::get<0>(a);
      const bool both = strategies[e].size() > 1 && fleets[e].size() > 1;
      if (std::get<1>(a) == std::get<1>(b) && OneMore(std::get<2>(b), std::get<2>(a))) {
        auto [c, a_wins, b_wins] = compare(a, b);  // the bigger fleet claimed better, whatever the count
        c.better = Name(a, both || strategies[e].size() > 1, true);
        c.worse = Name(b, both || strategies[e].size() > 1, true);
        c.holds = a_wins;
        out.push_back(c);
      } else if (std::get<2>(a) == std::get<2>(b) && i < j) {
        auto [c, a_wins, b_wins] = compare(a, b);
        const bool a_better = a_wins >= b_wins;
        c.better = Name(a_better ? a : b, true, both);
        c.worse = Name(a_better ? b : a, true, both);
        c.holds = a_better ? a_wins : b_wins;
        out.push_back(c);
      }
    }
  }
  return out;
}

std::string StructuresMarkdown(const std::vector<Spread>& spreads, const std::vector<Claim>& claims) {
  if (spreads.empty()) return "No experiment of this suite ran over several scenarios.\n";
  std::string out =
      "Score as a share of each scenario's points (mean over seeds), over the scenarios of each experiment.\n\n"
      "| experiment | strategy | fleet | scenarios | mean | sd | min | median | max | worst scenario |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : spreads) {
    out += fmt::format("| {} | {} | {} | {} | {:.1f}% | {:.1f} | {:.1f}% | {:.1f}% | {:.1f}% | {} |\n", s.experiment,
                       s.strategy, s.fleet.empty() ? "default" : s.fleet, s.scenarios, s.mean_pct, s.sd_pct, s.min_pct,
                       s.median_pct, s.max_pct, s.worst_scenario);
  }
  out += "\n| experiment | claim | holds on | ties |\n|---|---|---|---|\n";
  for (const auto& c : claims) {
    out += fmt::format("| {} | {} > {} | {} of {} | {} |\n", c.experiment, c.better, c.worse, c.holds, c.compared,
                       c.ties);
  }
  return out;
}

}  // namespace si::bench
