#pragma once
// What report.html and compare.html share: the page's head and style, the vehicles' colours (the
// web viewer's) and the score-vs-time plot.

#include <string>
#include <utility>
#include <vector>

#include "bench/svg_plot.h"
#include "sim/result.h"

namespace si::cli {

// "<!DOCTYPE html>" up to and including "<body>": the charset, the title (escaped here) and the style.
std::string HtmlPageHead(const std::string& title);

// One colour per vehicle of `roles` ("explorer" or another role), in their order: blues for explorers,
// warm tones for the others, as in the viewer (viewer/src/colors.ts).
std::vector<std::string> RoleColors(const std::vector<std::string>& roles);
std::vector<std::string> VehicleColors(const sim::MissionResult& result);

// The GCS score over mission time (a result's 1 Hz timeline), from (0, 0), labelled `label`.
bench::Series ScoreSeries(const std::vector<std::pair<double, double>>& timeline, const std::string& label);

// The score plot (<svg id="score-plot">): every series over [0, x_max], with a legend when there are
// several.
std::string ScorePlotSvg(const std::vector<bench::Series>& series, double x_max);

}  // namespace si::cli
