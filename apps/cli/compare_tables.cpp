#include "compare_tables.h"

#include <fmt/format.h>

#include <algorithm>

namespace si::cli {
namespace {

double Share(double score, double max_score) { return max_score > 0 ? 100.0 * score / max_score : 0.0; }

// The score at mission time t: the last sample at or before t (0 before the first).
double ScoreAt(const std::vector<std::pair<double, double>>& timeline, double t_s) {
  double score = 0.0;
  for (const auto& [time_s, s] : timeline) {
    if (time_s > t_s + 1e-9) break;
    score = s;
  }
  return score;
}

std::string AliveText(const VehicleFacts& v) { return v.alive ? "yes" : v.killed_by_fault ? "killed" : "lost"; }

std::string EntriesText(const std::vector<BoxEntry>& entries) {
  if (entries.empty()) return "none";
  std::string text;
  for (const BoxEntry& e : entries)
    text += fmt::format("{}{} at {:.1f} s", text.empty() ? "" : ", ", e.box + 1, e.time_s);
  return text;
}

std::vector<std::string> VehicleCells(const std::string& name, const char* run, const VehicleFacts& v) {
  return {name,
          run,
          v.role,
          AliveText(v),
          fmt::format("{:.1f}", v.distance_m),
          fmt::format("{:.1f}", v.own_score),
          fmt::format("{}", v.messages_sent),
          fmt::format("{:.1f}", static_cast<double>(v.bytes_sent) / 1e3),
          fmt::format("{:.1f}", v.gcs_link_s),
          EntriesText(v.entries)};
}

std::vector<std::string> VehicleDelta(const VehicleFacts& a, const VehicleFacts& b) {
  const double messages = static_cast<double>(b.messages_sent) - static_cast<double>(a.messages_sent);
  const double kb = (static_cast<double>(b.bytes_sent) - static_cast<double>(a.bytes_sent)) / 1e3;
  return {"",
          "B - A",
          "",
          "",
          fmt::format("{:+.1f}", b.distance_m - a.distance_m),
          fmt::format("{:+.1f}", b.own_score - a.own_score),
          fmt::format("{:+.0f}", messages),
          fmt::format("{:+.1f}", kb),
          fmt::format("{:+.1f}", b.gcs_link_s - a.gcs_link_s),
          ""};
}

std::vector<std::string> Absent(const std::string& name, const char* run) {
  return {name, run, "not in this run", "", "", "", "", "", "", ""};
}

std::string ModesText(const VehicleFacts& v) {
  std::string text;
  for (const ModeTime& m : v.modes) text += fmt::format("{}{} {:.1f} s", text.empty() ? "" : ", ", m.mode, m.seconds);
  return text.empty() ? "-" : text;
}

}  // namespace

Table RunsTable(const Comparison& c) {
  Table t{"runs",
          {"run", "folder", "strategy", "fleet", "seed", "limit s", "score", "share", "detected", "only this run"},
          {true, true, true, true, false, false, false, false, false, false},
          {}};
  auto row = [&](const char* name, const RunSummary& r, std::size_t only) {
    t.rows.push_back({name, r.path, r.strategy, r.fleet, fmt::format("{}", r.seed), fmt::format("{:g}", r.time_limit_s),
                      fmt::format("{:.1f}", r.score), fmt::format("{:.1f}%", Share(r.score, c.max_score)),
                      fmt::format("{}", r.points_detected), fmt::format("{}", only)});
  };
  row("A", c.a, c.only_a);
  row("B", c.b, c.only_b);
  const double points = static_cast<double>(c.b.points_detected) - static_cast<double>(c.a.points_detected);
  t.rows.push_back({"B - A", "", "", "", "", "", fmt::format("{:+.1f}", c.b.score - c.a.score),
                    fmt::format("{:+.1f}%", Share(c.b.score - c.a.score, c.max_score)), fmt::format("{:+.0f}", points),
                    ""});
  return t;
}

Table ScoreAtTable(const Comparison& c) {
  Table t{"score-at", {"run"}, {true}, {{"A"}, {"B"}}};
  const double end_s = std::max(c.a.time_limit_s, c.b.time_limit_s);
  constexpr int kSamples = 10;
  for (int k = 1; k <= kSamples; ++k) {
    const double t_s = end_s * k / kSamples;
    t.header.push_back(fmt::format("{:g} s", t_s));
    t.left.push_back(false);
    t.rows[0].push_back(fmt::format("{:.1f}", ScoreAt(c.a.timeline, t_s)));
    t.rows[1].push_back(fmt::format("{:.1f}", ScoreAt(c.b.timeline, t_s)));
  }
  return t;
}

Table BoxPointsTable(const Comparison& c) {
  Table t{"box-points", {"box", "points", "only A", "only B"}, {true, false, false, false}, {}};
  for (const BoxPoints& b : c.boxes) {
    t.rows.push_back({b.box < 0 ? std::string("in no box") : fmt::format("box {}", b.box + 1),
                      fmt::format("{}", b.points), fmt::format("{}", b.only_a), fmt::format("{}", b.only_b)});
  }
  t.rows.push_back(
      {"all", fmt::format("{:.0f}", c.max_score), fmt::format("{}", c.only_a), fmt::format("{}", c.only_b)});
  return t;
}

Table VehiclesTable(const Comparison& c) {
  Table t{"vehicles",
          {"vehicle", "run", "role", "alive", "flown m", "own score", "messages", "sent kB", "GCS link s",
           "boxes entered (first entry)"},
          {true, true, true, true, false, false, false, false, false, true},
          {}};
  for (const VehiclePair& p : c.vehicles) {
    t.rows.push_back(p.a ? VehicleCells(p.name, "A", *p.a) : Absent(p.name, "A"));
    t.rows.push_back(p.b ? VehicleCells("", "B", *p.b) : Absent("", "B"));
    if (p.a && p.b) t.rows.push_back(VehicleDelta(*p.a, *p.b));
  }
  return t;
}

Table ModesTable(const Comparison& c) {
  Table t{"modes", {"vehicle", "run", "time alive in each planner mode"}, {true, true, true}, {}};
  for (const VehiclePair& p : c.vehicles) {
    t.rows.push_back({p.name, "A", p.a ? ModesText(*p.a) : "not in this run"});
    t.rows.push_back({"", "B", p.b ? ModesText(*p.b) : "not in this run"});
  }
  return t;
}

}  // namespace si::cli
