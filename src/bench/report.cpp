#include "bench/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "bench/safety.h"
#include "bench/structures.h"
#include "bench/svg_plot.h"
#include "core/file.h"

namespace si::bench {
namespace {

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return out + "\"";
}

std::string Seconds(const std::optional<double>& t) { return t ? fmt::format("{:.0f}", *t) : ""; }

// The key a trial's curve is drawn under: its strategy, or its fleet in an experiment of one strategy
// and several fleets (the ablation).
std::string CurveLabel(const std::vector<TrialOutcome>& outcomes, const Trial& t) {
  std::set<std::string> strategies;
  std::set<std::string> fleets;
  for (const auto& o : outcomes) {
    if (o.trial.experiment != t.experiment) continue;
    strategies.insert(o.trial.strategy);
    fleets.insert(o.trial.fleet);
  }
  const std::string fleet = t.fleet.empty() ? "default fleet" : t.fleet;
  if (strategies.size() == 1 && fleets.size() > 1) return t.strategy + " " + fleet;
  if (fleets.size() > 1) return t.strategy + " " + fleet;
  return t.strategy;
}

}  // namespace

std::optional<double> TimeToReach(const std::vector<std::pair<double, double>>& timeline, double level) {
  for (const auto& [t, s] : timeline) {
    if (s >= level) return t;
  }
  return std::nullopt;
}

std::vector<Curve> Curves(const std::vector<TrialOutcome>& outcomes) {
  std::vector<Curve> curves;
  std::map<std::pair<std::string, std::string>, std::vector<const TrialOutcome*>> members;
  for (const auto& o : outcomes) {
    const std::string label = CurveLabel(outcomes, o.trial);
    const auto key = std::make_pair(o.trial.experiment, label);
    if (!members.contains(key)) {
      Curve c;
      c.experiment = o.trial.experiment;
      c.label = label;
      curves.push_back(c);
    }
    if (o.status == TrialStatus::kOk)
      members[key].push_back(&o);
    else
      members[key];
  }
  for (auto& c : curves) {
    const auto& list = members[{c.experiment, c.label}];
    c.trials = static_cast<int>(list.size());
    if (list.empty()) continue;
    std::size_t n = list.front()->timeline.size();
    for (const auto* o : list) n = std::min(n, o->timeline.size());
    c.mean_timeline.assign(n, {0.0, 0.0});
    for (const auto* o : list) {
      c.final_score += o->score / static_cast<double>(list.size());
      c.max_score = std::max(c.max_score, o->max_score);
      for (std::size_t i = 0; i < n; ++i) {
        c.mean_timeline[i].first = o->timeline[i].first;
        c.mean_timeline[i].second += o->timeline[i].second / static_cast<double>(list.size());
      }
    }
  }
  std::map<std::string, double> best;
  for (const auto& c : curves) best[c.experiment] = std::max(best[c.experiment], c.final_score);
  for (auto& c : curves) {
    const double b = best[c.experiment];
    if (b <= 0 || c.trials == 0) continue;
    c.t50_s = TimeToReach(c.mean_timeline, 0.5 * b);
    c.t80_s = TimeToReach(c.mean_timeline, 0.8 * b);
  }
  return curves;
}

std::string SummaryCsv(const std::vector<TrialOutcome>& outcomes) {
  const std::vector<Curve> curves = Curves(outcomes);
  std::map<std::string, double> best;
  for (const auto& c : curves) best[c.experiment] = std::max(best[c.experiment], c.final_score);
  std::string out =
      "trial,experiment,scenario,single_box,fleet,strategy,seed,time_limit_s,status,score,max_score,score_pct,"
      "t50_s,t80_s,collisions,structure_collisions,min_structure_distance_m,min_separation_m,survivors_moving,"
      "vehicles_alive,vehicles,comm_bytes,wall_time_s,error\n";
  for (const auto& o : outcomes) {
    const Trial& t = o.trial;
    const bool ok = o.status == TrialStatus::kOk;
    const double b = best[t.experiment];
    out += fmt::format("{},{},{},{},{},{},{},{:g},{},", CsvField(t.id), CsvField(t.experiment), CsvField(t.scenario),
                       t.single_box ? 1 : 0, CsvField(t.fleet), CsvField(t.strategy), t.seed, t.time_limit_s,
                       TrialStatusName(o.status));
    if (ok) {
      out += fmt::format("{:.3f},{:.0f},{:.2f},{},{},{},{},{:.3f},{:.3f},{},{},{},{},{:.2f},\n", o.score, o.max_score,
                         o.max_score > 0 ? 100.0 * o.score / o.max_score : 0.0,
                         Seconds(b > 0 ? TimeToReach(o.timeline, 0.5 * b) : std::nullopt),
                         Seconds(b > 0 ? TimeToReach(o.timeline, 0.8 * b) : std::nullopt), o.collisions,
                         o.structure_collisions, o.min_structure_distance_m, o.min_separation_m, o.survivors_moving,
                         o.vehicles_alive, o.vehicles, o.comm_bytes, o.wall_time_s);
    } else {
      out += fmt::format(",,,,,,,,,,,,,,{}\n", CsvField(o.error));
    }
  }
  return out;
}

std::string ComparisonMarkdown(const std::vector<Curve>& curves) {
  std::string out =
      "| experiment | curve | trials | final score | % of points | time to 50% of best | time to 80% of best |\n"
      "|---|---|---|---|---|---|---|\n";
  for (const auto& c : curves) {
    auto t = [](const std::optional<double>& v) { return v ? fmt::format("{:.0f} s", *v) : std::string("never"); };
    out +=
        fmt::format("| {} | {} | {} | {:.1f} | {:.1f}% | {} | {} |\n", c.experiment, c.label, c.trials, c.final_score,
                    c.max_score > 0 ? 100.0 * c.final_score / c.max_score : 0.0, t(c.t50_s), t(c.t80_s));
  }
  return out;
}

Status WriteReport(const std::vector<TrialOutcome>& outcomes, const std::filesystem::path& out_dir) {
  std::string jsonl;
  for (const auto& o : outcomes) jsonl += o.json + "\n";
  if (auto s = WriteFileAtomic(out_dir / "trials.jsonl", jsonl); !s) return s;
  if (auto s = WriteFileAtomic(out_dir / "summary.csv", SummaryCsv(outcomes)); !s) return s;
  const std::vector<Curve> curves = Curves(outcomes);
  if (auto s = WriteFileAtomic(out_dir / "comparison.md", ComparisonMarkdown(curves)); !s) return s;
  if (auto s = WriteFileAtomic(out_dir / "safety.md", SafetyMarkdown(SafetyRows(outcomes))); !s) return s;
  if (auto s = WriteFileAtomic(out_dir / "structures.md", StructuresMarkdown(Spreads(outcomes), Claims(outcomes))); !s)
    return s;
  std::vector<std::string> experiments;
  for (const auto& o : outcomes) {
    if (std::find(experiments.begin(), experiments.end(), o.trial.experiment) == experiments.end()) {
      experiments.push_back(o.trial.experiment);
    }
  }
  for (const auto& e : experiments) {
    std::vector<Series> series;
    std::string scenario;
    for (const auto& o : outcomes) {
      if (o.trial.experiment == e) scenario = o.trial.scenario + (o.trial.single_box ? ", one box" : "");
    }
    for (const auto& c : curves) {
      if (c.experiment == e) series.push_back({c.label, c.mean_timeline});
    }
    const std::string plot = LinePlotSvg(e + " (" + scenario + "): score vs time", "mission time [s]", "score", series);
    if (auto s = WriteFileAtomic(out_dir / ("score_vs_time_" + e + ".svg"), plot); !s) return s;
    std::set<std::string> fleets;
    for (const auto& o : outcomes) {
      if (o.trial.experiment == e) fleets.insert(o.trial.fleet);
    }
    if (fleets.size() > 1) {
      std::vector<Bar> bars;
      for (const auto& c : curves) {
        if (c.experiment == e) bars.push_back({c.label, c.final_score});
      }
      const std::string chart = BarChartSvg(e + " (" + scenario + "): final score by fleet", "final score", bars);
      if (auto s = WriteFileAtomic(out_dir / ("final_score_by_fleet_" + e + ".svg"), chart); !s) return s;
    }
  }
  return Ok{};
}

}  // namespace si::bench
