#pragma once
// What one trial left behind: `<id>.json` (the `run --json` result, written atomically by the trial
// itself) or `<id>.failed.json` (written by the runner: exit status and the trial's last error line).
// nlohmann/json stays inside the .cpp files.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "bench/suite.h"

namespace si::bench {

enum class TrialStatus { kOk, kFailed, kMissing };
const char* TrialStatusName(TrialStatus status);

struct TrialOutcome {
  Trial trial;
  TrialStatus status = TrialStatus::kMissing;
  std::string error;  // failed: why
  std::string json;   // ok: the result object as one line; failed / missing: a status object
  double score = 0.0;
  double max_score = 0.0;
  double time_limit_s = 0.0;
  std::size_t collisions = 0;            // collision events (two for two vehicles that touched)
  std::size_t structure_collisions = 0;  // of them: with the structure
  std::size_t gcs_collisions = 0;        // with the ground station
  double min_structure_distance_m = 0.0;  // the closest any vehicle came to the structure (sim/result.h)
  double min_separation_m = 0.0;          // the closest two vehicles came
  std::size_t survivors_moving = 0;       // alive at the end, neither home nor holding still
  std::vector<std::string> never_left_spawn;  // vehicles that stayed on the ground the whole mission
  std::vector<std::string> planner_errors;    // "node at t s: what", one per planner that threw
  std::size_t vehicles_alive = 0;
  std::size_t vehicles = 0;
  std::size_t comm_bytes = 0;
  double wall_time_s = 0.0;
  std::vector<std::pair<double, double>> timeline;  // (mission time s, score)
};

std::filesystem::path ResultPath(const std::filesystem::path& trials_dir, const Trial& trial);
std::filesystem::path FailurePath(const std::filesystem::path& trials_dir, const Trial& trial);
std::filesystem::path LogPath(const std::filesystem::path& trials_dir, const Trial& trial);

// True when the trial's result file exists and parses (a finished trial: skipped on resume).
bool HasResult(const std::filesystem::path& trials_dir, const Trial& trial);
// Reads what the trial left (ok, failed or missing). A result file that does not parse is a failure.
TrialOutcome ReadOutcome(const std::filesystem::path& trials_dir, const Trial& trial);
// The failure record's JSON text.
std::string FailureJson(const Trial& trial, const std::string& error);

// The trial matrix as JSON (matrix.json: what `bench collect` reads back) and its parser.
std::string MatrixJson(const std::string& suite, const std::vector<Trial>& trials);
Expected<std::vector<Trial>> ParseMatrixJson(const std::string& text, const std::string& source);

}  // namespace si::bench
