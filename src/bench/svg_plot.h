#pragma once
// Plots as SVG text (no dependencies): a line plot with one <polyline class="curve"> per series and a
// legend, and a bar chart with one <rect class="bar"> per value, and their text escaping and axis steps.
// The bench report's plots are files of their own; `report.html` (apps/cli/report_html.cpp) embeds a
// line plot and uses the escaping and steps for its map.

#include <string>
#include <utility>
#include <vector>

namespace si::bench {

struct Series {
  std::string label;
  std::vector<std::pair<double, double>> points;  // (x, y), x increasing
};

// How a line plot is drawn. The defaults make a standalone file with a title and a legend.
struct PlotStyle {
  std::string id;          // the <svg> element's id attribute (none when empty)
  bool standalone = true;  // a file of its own: the SVG namespace, a white background, a font
  bool legend = true;      // series labels at the right
  double x_max = 0.0;      // the x axis ends here (at least the largest x); 0: at the largest x
  double height_px = 440;  // width 720
};

std::string LinePlotSvg(const std::string& title, const std::string& x_label, const std::string& y_label,
                        const std::vector<Series>& series, const PlotStyle& style = {});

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
