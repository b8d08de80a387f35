#pragma once
// Reads back the result JSON that `run` and `ros` write (sim/result_json.h) into a MissionResult: what
// compare needs of it (the run's identity, score, timeline and per vehicle what compare shows). Every
// key it reads must be there with its type; the others are not read. nlohmann/json stays inside
// result_reader.cpp.

#include <string>

#include "core/error.h"
#include "sim/result.h"

namespace si::cli {

// `source` names the file in errors, with the key that is missing or of the wrong type.
Expected<sim::MissionResult> ParseResultJson(const std::string& text, const std::string& source);

}  // namespace si::cli
