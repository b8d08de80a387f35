#pragma once
// A finished run folder as `run --out` and `ros --out` leave it: its result.json (written last, so its
// presence means the run completed) and its mission.replay, read and checked against each other.

#include <string>

#include "core/error.h"
#include "sim/replay.h"
#include "sim/result.h"

namespace si::cli {

struct RunFolder {
  std::string path;  // as the user named it
  sim::MissionResult result;
  sim::Replay replay;
};

// Errors name the folder or file and what is wrong with it: no such folder, not a folder, no
// result.json, a result.json or mission.replay that does not parse, or the two disagreeing on the
// vehicles.
Expected<RunFolder> LoadRunFolder(const std::string& path);

}  // namespace si::cli
