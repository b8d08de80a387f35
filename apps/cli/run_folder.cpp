#include "run_folder.h"

#include <fmt/format.h>

#include <filesystem>

#include "core/file.h"
#include "result_reader.h"

namespace si::cli {

Expected<RunFolder> LoadRunFolder(const std::string& path) {
  const std::filesystem::path dir(path);
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) return Error{path + ": no such folder"};
  if (!std::filesystem::is_directory(dir, ec)) return Error{path + ": not a folder (expected a run --out folder)"};
  const std::filesystem::path result_file = dir / "result.json";
  if (!std::filesystem::exists(result_file, ec)) {
    return Error{result_file.string() + ": missing (not a run folder, or its run did not finish)"};
  }
  auto text = ReadFile(result_file);
  if (!text) return text.error();
  auto result = ParseResultJson(*text, result_file.string());
  if (!result) return result.error();
  auto replay = sim::LoadReplay(dir / "mission.replay");
  if (!replay) return replay.error();
  RunFolder run{path, std::move(*result), std::move(*replay)};
  const std::size_t in_result = run.result.vehicles.size();
  for (const sim::ReplayFrame& frame : run.replay.frames) {
    if (frame.vehicles.size() != in_result) {
      return Error{fmt::format("{}: result.json has {} vehicles, mission.replay's frame at {:.1f} s has {}", path,
                               in_result, frame.time_s, frame.vehicles.size())};
    }
  }
  if (run.replay.interest_points.size() != static_cast<std::size_t>(run.result.max_score)) {
    return Error{fmt::format("{}: result.json counts {:.0f} interest points, mission.replay has {}", path,
                             run.result.max_score, run.replay.interest_points.size())};
  }
  return run;
}

}  // namespace si::cli
