#include "mission_outputs.h"

#include <fmt/format.h>

#include <algorithm>
#include <iostream>

#include "core/file.h"
#include "report_html.h"
#include "sim/result_json.h"

namespace si::cli {

void Progress::operator()(double t_s, double limit_s, double score) {
  if (!line_.enabled()) return;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rtf = wall > 0 ? t_s / wall : 0.0;
  const double fraction = limit_s > 0 ? std::min(1.0, t_s / limit_s) : 1.0;
  const int percent = static_cast<int>(fraction * 100.0);
  if (!line_.tty() && percent / 10 == last_decile_) return;
  last_decile_ = percent / 10;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction * kWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kWidth, '.');
  line_.Update(
      fmt::format("[{}] {:>6.0f}/{:.0f} s  score {:>8.1f}  {:>5.0f}x real time", bar, t_s, limit_s, score, rtf));
}

void PrintSummary(const sim::MissionResult& r, std::size_t box_count) {
  std::cout << fmt::format("mission  {} / {} / {}  ({:g} s, comm {})\n", r.scenario, r.fleet, r.strategy,
                           r.time_limit_s, r.comm_mode);
  std::cout << fmt::format("score    {:.1f} of {:.0f}  ({:.1f}%), {} points detected\n", r.score, r.max_score,
                           r.max_score > 0 ? 100.0 * r.score / r.max_score : 0.0, r.points_detected);
  // Without planner ticks (the ros command: the nodes plan outside the simulator) there is nothing to time.
  const std::string planners = r.profile.planner_ticks > 0
                                   ? fmt::format("planner tick median {:.3f} ms, p99 {:.2f} ms",
                                                 r.profile.planner_tick_median_ms, r.profile.planner_tick_p99_ms)
                                   : std::string("no planner ran in the simulator");
  std::cout << fmt::format("time     {:.1f} s wall, {:.0f}x real time; {}\n", r.wall_time_s, r.real_time_factor,
                           planners);
  std::cout << fmt::format("  {:<14} {:<12} {:>7} {:>6} {:>9} {:>9} {:>10} {:>9} {:>11}\n", "vehicle", "role", "alive",
                           "end", "boxes in", "flown m", "own score", "sent kB", "closest m");
  for (const auto& v : r.vehicles) {
    const char* end = !v.alive ? "-" : v.ended_home ? "home" : v.ended_still ? "still" : "moving";
    const std::string closest = v.min_structure_distance_m < sim::kNearMissRange_m
                                    ? fmt::format("{:.2f}", v.min_structure_distance_m)
                                    : fmt::format(">= {:g}", sim::kNearMissRange_m);
    std::cout << fmt::format("  {:<14} {:<12} {:>7} {:>6} {:>9} {:>9.0f} {:>10.1f} {:>9.1f} {:>11}\n", v.name, v.role,
                             v.alive ? "yes" : (v.killed_by_fault ? "killed" : "NO"), end,
                             fmt::format("{}/{}", v.boxes_entered.size(), box_count), v.distance_m, v.best_record_sum,
                             static_cast<double>(v.comm_bytes_sent) / 1000.0, closest);
  }
  if (r.min_separation_m < sim::kNearMissRange_m) {
    std::cout << fmt::format("  closest two vehicles came: {:.2f} m (centre to centre)\n", r.min_separation_m);
  }
  for (const auto& c : r.collisions) {
    std::cout << fmt::format("  collision at {:.1f} s: {} hit {} at ({:.1f}, {:.1f}, {:.1f})\n", c.time_s, c.vehicle,
                             c.other, c.position_m.x(), c.position_m.y(), c.position_m.z());
  }
  for (const auto& f : r.faults) std::cout << fmt::format("  fault at {:.1f} s: {}\n", f.time_s, f.what);
  for (const auto& v : r.vehicles) {
    if (v.never_left_spawn()) std::cout << fmt::format("  NEVER LEFT ITS SPAWN: {}\n", v.name);
  }
  for (const auto& e : r.planner_errors) {
    std::cout << fmt::format("  PLANNER ERROR at {:.1f} s: {} threw: {}\n", e.time_s, e.node, e.what);
  }
  for (const auto& w : r.warnings) std::cout << "  warning: " << w << "\n";
}

Expected<std::unique_ptr<sim::ReplayWriter>> OpenMissionFolder(const std::string& out_dir,
                                                               const std::string& config_json,
                                                               const Scenario& scenario) {
  if (out_dir.empty()) return std::unique_ptr<sim::ReplayWriter>();
  const std::filesystem::path out(out_dir);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) return Error{"--out " + out_dir + ": cannot create the folder: " + ec.message()};
  return sim::ReplayWriter::Open(out / "mission.replay", config_json, scenario);
}

Status WriteMissionFiles(const std::filesystem::path& out, const sim::MissionResult& result,
                         const std::string& result_json, sim::ReplayWriter& replay, const std::string& command) {
  if (auto s = replay.Close(); !s) return s;
  if (auto s = WriteFileAtomic(out / "timeline.csv", sim::TimelineCsv(result)); !s) return s;
  // report.html reads the trajectories back from the replay just written.
  auto written = sim::LoadReplay(out / "mission.replay");
  if (!written) return written.error();
  if (auto s = WriteFileAtomic(out / "report.html", ReportHtml(result, *written, command)); !s) return s;
  // result.json last: its presence means the run finished and every other file is complete.
  return WriteFileAtomic(out / "result.json", result_json + "\n");
}

}  // namespace si::cli
