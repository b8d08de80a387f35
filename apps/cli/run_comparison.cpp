#include "run_comparison.h"

#include <fmt/format.h>

#include <algorithm>

namespace si::cli {
namespace {

bool SamePoints(const sim::Replay& a, const sim::Replay& b) {
  return a.interest_points.size() == b.interest_points.size() &&
         std::equal(a.interest_points.begin(), a.interest_points.end(), b.interest_points.begin(),
                    [](const InterestPoint& p, const InterestPoint& q) { return p.position_m == q.position_m; });
}

bool SameBoxes(const sim::Replay& a, const sim::Replay& b) {
  return a.boxes.size() == b.boxes.size() &&
         std::equal(a.boxes.begin(), a.boxes.end(), b.boxes.begin(), [](const OrientedBox& p, const OrientedBox& q) {
           return p.center_m == q.center_m && p.size_m == q.size_m && p.R_world_box == q.R_world_box;
         });
}

Status CheckSameScenario(const RunFolder& a, const RunFolder& b) {
  const std::string both = fmt::format("{} ({}) and {} ({})", a.path, a.result.scenario, b.path, b.result.scenario);
  if (a.result.scenario != b.result.scenario) return Error{both + " fly different scenarios: nothing to compare"};
  if (!SamePoints(a.replay, b.replay)) {
    return Error{both + ": same scenario name but other interest points (was its file changed?): nothing to compare"};
  }
  if (!SameBoxes(a.replay, b.replay)) {
    return Error{both + ": same scenario name but other inspection boxes (--single-box?): nothing to compare"};
  }
  return Ok{};
}

RunSummary Summarise(const RunFolder& run, const RunFacts& facts) {
  const sim::MissionResult& r = run.result;
  return {run.path,    r.strategy,
          r.fleet,     r.seed,
          r.comm_mode, r.time_limit_s,
          r.score,     static_cast<std::size_t>(std::count(facts.detected.begin(), facts.detected.end(), true)),
          r.timeline};
}

std::vector<VehiclePair> PairVehicles(const RunFacts& a, const RunFacts& b) {
  std::vector<VehiclePair> pairs;
  for (const VehicleFacts& v : a.vehicles) pairs.push_back({v.name, v, std::nullopt});
  for (const VehicleFacts& v : b.vehicles) {
    const auto it = std::find_if(pairs.begin(), pairs.end(), [&](const VehiclePair& p) { return p.name == v.name; });
    if (it != pairs.end() && !it->b) {
      it->b = v;
    } else {
      pairs.push_back({v.name, std::nullopt, v});
    }
  }
  return pairs;
}

void CountPoints(const sim::Replay& replay, const RunFacts& a, const RunFacts& b, Comparison& c) {
  const std::vector<int> in_box = PointBoxes(replay);
  c.boxes.clear();
  for (std::size_t box = 0; box < replay.boxes.size(); ++box) c.boxes.push_back({static_cast<int>(box), 0, 0, 0});
  BoxPoints outside{-1, 0, 0, 0};
  for (std::size_t p = 0; p < in_box.size(); ++p) {
    BoxPoints& box = in_box[p] < 0 ? outside : c.boxes[static_cast<std::size_t>(in_box[p])];
    ++box.points;
    const bool by_a = a.detected[p];
    const bool by_b = b.detected[p];
    c.detected_by_both += by_a && by_b;
    c.only_a += by_a && !by_b;
    c.only_b += by_b && !by_a;
    box.only_a += by_a && !by_b;
    box.only_b += by_b && !by_a;
  }
  if (outside.points > 0) c.boxes.push_back(outside);
}

std::vector<std::string> SetupNotes(const sim::MissionResult& a, const sim::MissionResult& b) {
  std::vector<std::string> notes;
  if (a.time_limit_s != b.time_limit_s) {
    notes.push_back(fmt::format("different time limits: A {:g} s, B {:g} s", a.time_limit_s, b.time_limit_s));
  }
  if (a.fleet != b.fleet) notes.push_back(fmt::format("different fleets: A {}, B {}", a.fleet, b.fleet));
  if (a.comm_mode != b.comm_mode) {
    notes.push_back(fmt::format("different comm models: A {}, B {}", a.comm_mode, b.comm_mode));
  }
  return notes;
}

}  // namespace

Expected<Comparison> CompareRuns(const RunFolder& a, const RunFolder& b) {
  if (auto same = CheckSameScenario(a, b); !same) return same.error();
  const RunFacts facts_a = ExtractFacts(a);
  const RunFacts facts_b = ExtractFacts(b);
  Comparison c;
  c.scenario = a.result.scenario;
  c.max_score = a.result.max_score;
  c.a = Summarise(a, facts_a);
  c.b = Summarise(b, facts_b);
  c.vehicles = PairVehicles(facts_a, facts_b);
  CountPoints(a.replay, facts_a, facts_b, c);
  c.modes_recorded = facts_a.has_status || facts_b.has_status;
  c.notes = SetupNotes(a.result, b.result);
  return c;
}

}  // namespace si::cli
