#pragma once
// What `run` (and `ros`) show and write for a mission: the progress line while it flies, the summary
// table, and the files under --out (result.json last, so that its presence means the rest is complete).

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>

#include "core/error.h"
#include "progress_line.h"
#include "scenario/scenario.h"
#include "sim/replay.h"
#include "sim/result.h"

namespace si::cli {

// The run's progress (progress_line.h): every update on a terminal, one line per 10% in logs.
class Progress {
 public:
  explicit Progress(bool enabled) : line_(enabled) {}
  void operator()(double t_s, double limit_s, double score);
  void Done() { line_.Done(); }

 private:
  ProgressLine line_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// One verdict line per vehicle: alive, where it ended (home, holding still or moving), the boxes it flew
// in, its distance and score, the closest it came to the structure.
void PrintSummary(const sim::MissionResult& r, std::size_t box_count);

// With --out DIR (`out_dir` not empty): creates the folder and opens its mission.replay; else null.
Expected<std::unique_ptr<sim::ReplayWriter>> OpenMissionFolder(const std::string& out_dir,
                                                               const std::string& config_json,
                                                               const Scenario& scenario);

// Closes the replay and writes timeline.csv, report.html (from the replay just written) and, last,
// result.json (`result_json`) under `out`. `command` ("run" or "ros") is what the report says wrote it.
Status WriteMissionFiles(const std::filesystem::path& out, const sim::MissionResult& result,
                         const std::string& result_json, sim::ReplayWriter& replay, const std::string& command);

}  // namespace si::cli
