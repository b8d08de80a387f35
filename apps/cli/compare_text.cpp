#include "compare_text.h"

#include <fmt/format.h>

#include <algorithm>

#include "compare_notes.h"

namespace si::cli {
namespace {

std::string TableLine(const Table& t, const std::vector<std::string>& cells, const std::vector<std::size_t>& widths) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::size_t pad = widths[i] - std::min(widths[i], cells[i].size());
    line += "  ";
    line += t.left[i] ? cells[i] + std::string(pad, ' ') : std::string(pad, ' ') + cells[i];
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line + "\n";
}

}  // namespace

std::string TableText(const Table& t) {
  std::vector<std::size_t> widths;
  for (const std::string& h : t.header) widths.push_back(h.size());
  for (const auto& row : t.rows) {
    for (std::size_t i = 0; i < row.size() && i < widths.size(); ++i) widths[i] = std::max(widths[i], row[i].size());
  }
  std::string text = TableLine(t, t.header, widths);
  for (const auto& row : t.rows) text += TableLine(t, row, widths);
  return text;
}

std::string CompareText(const Comparison& c) {
  std::string text = fmt::format("compare  {}, {:.0f} interest points\n", c.scenario, c.max_score);
  text += TableText(RunsTable(c));
  for (const std::string& note : c.notes) text += "  note: " + note + "\n";
  text += "score at\n" + TableText(ScoreAtTable(c));
  text += "points   detected " + PointsLine(c) + "\n" + TableText(BoxPointsTable(c));
  text += "vehicles (matched by name)\n" + TableText(VehiclesTable(c));
  text += std::string("teams    ") + kTeamsNote + "\n";
  text += std::string("uploads  ") + kUploadsNote + "\n";
  if (!c.modes_recorded) return text + "modes    " + kNoModesNote + "\n";
  return text + "modes    " + kModesNote + "\n" + TableText(ModesTable(c));
}

}  // namespace si::cli
