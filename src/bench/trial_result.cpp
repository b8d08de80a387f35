#include "bench/trial_result.h"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "core/file.h"
#include "sim/result.h"

namespace si::bench {

const char* TrialStatusName(TrialStatus status) {
  switch (status) {
    case TrialStatus::kOk:
      return "ok";
    case TrialStatus::kFailed:
      return "failed";
    case TrialStatus::kMissing:
      return "missing";
  }
  return "missing";
}

std::filesystem::path ResultPath(const std::filesystem::path& dir, const Trial& t) { return dir / (t.id + ".json"); }
std::filesystem::path FailurePath(const std::filesystem::path& dir, const Trial& t) {
  return dir / (t.id + ".failed.json");
}
std::filesystem::path LogPath(const std::filesystem::path& dir, const Trial& t) { return dir / (t.id + ".log"); }

namespace {

nlohmann::json TrialJson(const Trial& t) {
  return {{"index", t.index},
          {"id", t.id},
          {"experiment", t.experiment},
          {"scenario", t.scenario},
          {"single_box", t.single_box},
          {"fleet", t.fleet},
          {"strategy", t.strategy},
          {"seed", t.seed},
          {"time_limit_s", t.time_limit_s}};
}

bool ParseResult(const std::string& text, TrialOutcome& o) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("score") || !j.contains("timeline")) return false;
  try {
    o.score = j.at("score").get<double>();
    o.max_score = j.value("max_score", 0.0);
    o.time_limit_s = j.value("time_limit_s", 0.0);
    o.collisions = 0;
    if (j.contains("collisions")) {
      for (const auto& c : j.at("collisions")) {
        ++o.collisions;
        const std::string other = c.value("other", "");
        o.structure_collisions += other == "structure" ? 1 : 0;
        o.gcs_collisions += other == "gcs" ? 1 : 0;
      }
    }
    o.min_separation_m = j.value("min_separation_m", sim::kNearMissRange_m);
    o.min_structure_distance_m = sim::kNearMissRange_m;
    o.survivors_moving = 0;
    o.vehicles_alive = j.value("vehicles_alive", std::size_t{0});
    o.vehicles = j.contains("vehicles") ? j.at("vehicles").size() : 0;
    if (j.contains("vehicles")) {
      for (const auto& v : j.at("vehicles")) {
        o.min_structure_distance_m =
            std::min(o.min_structure_distance_m, v.value("min_structure_distance_m", sim::kNearMissRange_m));
        const bool settled = v.value("ended_home", false) || v.value("ended_still", false);
        o.survivors_moving += v.value("alive", false) && !settled ? 1 : 0;
        if (v.value("never_left_spawn", false)) o.never_left_spawn.push_back(v.value("name", std::string("?")));
      }
    }
    if (j.contains("planner_errors")) {
      for (const auto& e : j.at("planner_errors")) {
        o.planner_errors.push_back(fmt::format("{} at {:.1f} s: {}", e.value("node", std::string("?")),
                                               e.value("time_s", 0.0), e.value("what", std::string())));
      }
    }
    o.comm_bytes = j.value("comm_bytes", std::size_t{0});
    o.wall_time_s = j.value("wall_time_s", 0.0);
    for (const auto& p : j.at("timeline")) o.timeline.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
    o.json = j.dump();
  } catch (const nlohmann::json::exception&) {
    return false;
  }
  return true;
}

}  // namespace

bool HasResult(const std::filesystem::path& dir, const Trial& trial) {
  auto text = ReadFile(ResultPath(dir, trial), std::size_t{1} << 28);
  if (!text) return false;
  TrialOutcome o;
  return ParseResult(*text, o);
}

std::string FailureJson(const Trial& trial, const std::string& error) {
  nlohmann::json j = {{"status", "failed"}, {"error", error}, {"trial", TrialJson(trial)}};
  return j.dump();
}

TrialOutcome ReadOutcome(const std::filesystem::path& dir, const Trial& trial) {
  TrialOutcome o;
  o.trial = trial;
  std::error_code ec;
  if (std::filesystem::exists(ResultPath(dir, trial), ec)) {
    auto text = ReadFile(ResultPath(dir, trial), std::size_t{1} << 28);
    if (text && ParseResult(*text, o)) {
      o.status = TrialStatus::kOk;
      return o;
    }
    o.status = TrialStatus::kFailed;
    o.error = "result file " + ResultPath(dir, trial).string() + " does not parse";
    o.json = FailureJson(trial, o.error);
    return o;
  }
  if (std::filesystem::exists(FailurePath(dir, trial), ec)) {
    auto text = ReadFile(FailurePath(dir, trial), std::size_t{1} << 20);
    o.status = TrialStatus::kFailed;
    const auto j = text ? nlohmann::json::parse(*text, nullptr, false) : nlohmann::json();
    o.error = j.is_object() && j.contains("error") && j["error"].is_string() ? j["error"].get<std::string>()
                                                                             : "unreadable failure record";
    o.json = FailureJson(trial, o.error);
    return o;
  }
  o.status = TrialStatus::kMissing;
  o.error = "no result";
  o.json = nlohmann::json({{"status", "missing"}, {"trial", TrialJson(trial)}}).dump();
  return o;
}

std::string MatrixJson(const std::string& suite, const std::vector<Trial>& trials) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& t : trials) list.push_back(TrialJson(t));
  return nlohmann::json({{"suite", suite}, {"trials", list}}).dump(1) + "\n";
}

Expected<std::vector<Trial>> ParseMatrixJson(const std::string& text, const std::string& source) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("trials") || !j["trials"].is_array()) {
    return Error{source + ": not a bench matrix (expected an object with a 'trials' list)"};
  }
  std::vector<Trial> trials;
  try {
    for (const auto& item : j["trials"]) {
      Trial t;
      t.index = item.at("index").get<std::size_t>();
      t.id = item.at("id").get<std::string>();
      t.experiment = item.at("experiment").get<std::string>();
      t.scenario = item.at("scenario").get<std::string>();
      t.single_box = item.at("single_box").get<bool>();
      t.fleet = item.at("fleet").get<std::string>();
      t.strategy = item.at("strategy").get<std::string>();
      t.seed = item.at("seed").get<std::uint64_t>();
      t.time_limit_s = item.at("time_limit_s").get<double>();
      if (t.id.empty() || t.id.find('/') != std::string::npos || t.id.find("..") != std::string::npos) {
        return Error{source + ": trial " + std::to_string(trials.size()) + ": bad id '" + t.id + "'"};
      }
      trials.push_back(std::move(t));
    }
  } catch (const nlohmann::json::exception& e) {
    return Error{source + ": trial " + std::to_string(trials.size()) + ": " + e.what()};
  }
  return trials;
}

}  // namespace si::bench
