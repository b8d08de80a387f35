#pragma once
// Plots as standalone SVG text (no dependencies): a line plot with one <polyline class="curve"> per
// series and a legend, and a bar chart with one <rect class="bar"> per value; and the text escaping and
// axis steps that `report.html` (apps/cli/report_html.cpp) uses too.

#include <string>
#include <utility>
#include <vector>

namespace si::bench {

struct Series {
  std::string label;
  std::vector<std::pair<double, double>> points;  // (x, y), x increasing
};

std::string LinePlotSvg(const std::string& title, const std::string& x_label, const std::string& y_label,
                        const std::vector<Series>& series);

struct Bar {
  std::string label;
  double value = 0.0;
};
std::string BarChartSvg(const std::string& title, const std::string& y_label, const std::vector<Bar>& bars);

// Escapes &, <, >, " for SVG/XML text and attributes.
std::string XmlEscape(const std::string& text);

// A "nice" axis step (1, 2 or 5 x 10^k) giving about `count` intervals up to `max` (1 when max <= 0).
double NiceTickStep(double max, int count);

}  // namespace si::bench
