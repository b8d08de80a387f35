#pragma once
// The sentences compare.html and the text share: what the runs do not record, and the headings' notes.

#include <string>

#include "run_comparison.h"

namespace si::cli {

inline constexpr const char* kTeamsNote = "neither run records which team a vehicle was in";
inline constexpr const char* kUploadsNote =
    "neither run records uploads per vehicle; GCS link s is the time a vehicle was alive in line of sight of the "
    "GCS, when its captures upload";
inline constexpr const char* kNoModesNote = "neither run records planner statuses (phases or modes)";
inline constexpr const char* kModesNote =
    "a mode is the leading words of the planner status the replay records (about 10 Hz)";

// "only by A: n, only by B: m, by both: k (of N interest points)".
std::string PointsLine(const Comparison& c);

}  // namespace si::cli
