#pragma once
// report.html: one self-contained page (inline CSS and SVG, no scripts, no network) with the result
// table, the score-vs-time plot and a top-down view of the structure, the boxes and the trajectories.

#include <string>

#include "sim/replay.h"
#include "sim/result.h"

namespace si::cli {

// `replay` gives the mesh, the boxes, the GCS and the trajectories (its frames, about 10 Hz); `command`
// names what wrote the run ("run" or "ros").
std::string ReportHtml(const sim::MissionResult& result, const sim::Replay& replay, const std::string& command);

}  // namespace si::cli
