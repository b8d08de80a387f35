#include "compare_html.h"

#include <fmt/format.h>

#include <algorithm>

#include "bench/svg_plot.h"
#include "compare_notes.h"
#include "report_parts.h"

namespace si::cli {
namespace {

std::string Paragraph(const std::string& text) { return "<p class=\"muted\">" + bench::XmlEscape(text) + "</p>\n"; }

std::string ComparePlot(const Comparison& c) {
  return ScorePlotSvg(
      {ScoreSeries(c.a.timeline, "A: " + c.a.strategy), ScoreSeries(c.b.timeline, "B: " + c.b.strategy)},
      std::max(c.a.time_limit_s, c.b.time_limit_s));
}

}  // namespace

std::string TableHtml(const Table& t) {
  std::string html = "<table id=\"" + bench::XmlEscape(t.id) + "\">\n<tr>";
  for (std::size_t i = 0; i < t.header.size(); ++i) {
    html += std::string(t.left[i] ? "<th class=\"text\">" : "<th>") + bench::XmlEscape(t.header[i]) + "</th>";
  }
  html += "</tr>\n";
  for (const auto& row : t.rows) {
    html += "<tr>";
    for (std::size_t i = 0; i < row.size(); ++i) {
      html += std::string(t.left[i] ? "<td class=\"text\">" : "<td>") + bench::XmlEscape(row[i]) + "</td>";
    }
    html += "</tr>\n";
  }
  return html + "</table>\n";
}

std::string CompareHtml(const Comparison& c) {
  const std::string title = fmt::format("{}: {} against {}", c.scenario, c.a.strategy, c.b.strategy);
  std::string html = HtmlPageHead("swarm-inspect compare: " + title);
  html += "<h1>" + bench::XmlEscape(title) + "</h1>\n";
  html += Paragraph(fmt::format("A: {}, B: {}; {:.0f} interest points", c.a.path, c.b.path, c.max_score));
  html += "<h2>Runs</h2>\n" + TableHtml(RunsTable(c));
  for (const std::string& note : c.notes) html += Paragraph("note: " + note);
  html += "<div class=\"plots\">\n<div><h2>Score vs time</h2>\n" + ComparePlot(c) + "</div>\n</div>\n";
  html += "<h2>Score at</h2>\n" + TableHtml(ScoreAtTable(c));
  html += "<h2>Interest points detected by one run only</h2>\n" + Paragraph(PointsLine(c));
  html += TableHtml(BoxPointsTable(c));
  html += "<h2>Vehicles (matched by name)</h2>\n" + TableHtml(VehiclesTable(c));
  html += Paragraph(std::string("teams: ") + kTeamsNote) + Paragraph(std::string("uploads: ") + kUploadsNote);
  html += "<h2>Planner modes</h2>\n";
  html += c.modes_recorded ? Paragraph(kModesNote) + TableHtml(ModesTable(c)) : Paragraph(kNoModesNote);
  html += "<p class=\"muted\">Written by swarm-inspect compare --out (docs/compare.md).</p>\n</body>\n</html>\n";
  return html;
}

}  // namespace si::cli
