#pragma once
// The JSON form of a MissionResult (what `run --json` prints and `result.json` holds), and the 1 Hz
// score timeline as CSV. nlohmann/json stays inside result_json.cpp.

#include <string>

#include "sim/result.h"

namespace si::sim {

// `config_json`: the resolved configuration to embed under "config" (a JSON object text, or "").
// With include_wall_time = false the non-deterministic fields are left out (for determinism hashes).
std::string ResultToJson(const MissionResult& result, const std::string& config_json, bool include_wall_time = true);
std::string TimelineCsv(const MissionResult& result);

}  // namespace si::sim
