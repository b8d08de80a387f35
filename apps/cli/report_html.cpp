#include "report_html.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "bench/svg_plot.h"
#include "report_parts.h"

namespace si::cli {
namespace {

std::string TopDown(const sim::MissionResult& r, const sim::Replay& replay) {
  constexpr double kSize = 720, kMargin = 24;
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
  auto grow = [&](double px, double py) {
    min_x = std::min(min_x, px);
    max_x = std::max(max_x, px);
    min_y = std::min(min_y, py);
    max_y = std::max(max_y, py);
  };
  // The boxes, the trajectories and the GCS set the view (a mesh may include a large ground plane;
  // whatever lies outside is clipped by the viewBox).
  for (const auto& box : replay.boxes) {
    for (double u : {-0.5, 0.5}) {
      for (double v : {-0.5, 0.5}) {
        const Vec3 p = box.ToWorld(Vec3(u * box.size_m.x(), v * box.size_m.y(), 0));
        grow(p.x(), p.y());
      }
    }
  }
  if (replay.boxes.empty()) {
    for (const auto& v : replay.mesh.vertices_m) grow(static_cast<double>(v.x()), static_cast<double>(v.y()));
  }
  for (const auto& f : replay.frames) {
    for (const auto& v : f.vehicles) grow(v.position_m.x(), v.position_m.y());
  }
  grow(replay.gcs_position_m.x(), replay.gcs_position_m.y());
  if (!std::isfinite(min_x)) {
    min_x = min_y = -1;
    max_x = max_y = 1;
  }
  const double pad = 0.05 * std::max(max_x - min_x, max_y - min_y);
  min_x -= pad;
  min_y -= pad;
  max_x += pad;
  max_y += pad;
  const double span_x = std::max(max_x - min_x, 1.0);
  const double span_y = std::max(max_y - min_y, 1.0);
  const double span = std::max(span_x, span_y);
  // Width fixed; the height follows the extent (between 320 px and square).
  const double width = kSize;
  const double height =
      std::clamp((kSize - 2 * kMargin) * span_y / span_x, 320.0 - 2 * kMargin, kSize - 2 * kMargin) + 2 * kMargin;
  const double scale = std::min((width - 2 * kMargin) / span_x, (height - 2 * kMargin) / span_y);
  // North (+y) up: SVG y grows downwards.
  auto sx = [&](double wx) { return kMargin + (wx - min_x) * scale; };
  auto sy = [&](double wy) { return height - kMargin - (wy - min_y) * scale; };
  std::string svg = fmt::format(
      "<svg id=\"top-down\" viewBox=\"0 0 {0:.0f} {1:.0f}\" width=\"{0:.0f}\" height=\"{1:.0f}\" role=\"img\" "
      "aria-label=\"top-down view of the trajectories\">\n<g class=\"mesh\">",
      width, height);
  for (const auto& t : replay.mesh.triangles) {
    const Vec3 a = replay.mesh.vertices_m[t[0]].cast<double>();
    const Vec3 b = replay.mesh.vertices_m[t[1]].cast<double>();
    const Vec3 c = replay.mesh.vertices_m[t[2]].cast<double>();
    // Skip triangles seen edge-on from above: they add nothing but bytes.
    const double area = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (std::abs(area) < 1e-4) continue;
    svg += fmt::format("<path d=\"M{:.1f} {:.1f}L{:.1f} {:.1f}L{:.1f} {:.1f}Z\"/>", sx(a.x()), sy(a.y()), sx(b.x()),
                       sy(b.y()), sx(c.x()), sy(c.y()));
  }
  svg += "</g>\n<g class=\"boxes\">";
  for (const auto& box : replay.boxes) {
    svg += "<polygon points=\"";
    for (const auto& [u, v] : std::array<std::pair<double, double>, 4>{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}}) {
      const Vec3 p = box.ToWorld(Vec3(u * box.size_m.x() / 2, v * box.size_m.y() / 2, 0));
      svg += fmt::format("{:.1f},{:.1f} ", sx(p.x()), sy(p.y()));
    }
    svg += "\"/>";
  }
  svg += "</g>\n";
  const auto colors = VehicleColors(r);
  for (std::size_t i = 0; i < r.vehicles.size(); ++i) {
    svg += fmt::format("<polyline class=\"trail\" stroke=\"{}\" points=\"", colors[i]);
    // At most about 2,000 points a trajectory.
    const std::size_t stride = std::max<std::size_t>(1, replay.frames.size() / 2000);
    const sim::ReplayVehicle* last = nullptr;
    for (std::size_t f = 0; f < replay.frames.size(); f += stride) {
      if (i >= replay.frames[f].vehicles.size()) break;
      last = &replay.frames[f].vehicles[i];
      svg += fmt::format("{:.1f},{:.1f} ", sx(last->position_m.x()), sy(last->position_m.y()));
    }
    svg += "\"/>\n";
    if (last != nullptr) {
      svg += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\"><title>{}</title></circle>\n",
                         sx(last->position_m.x()), sy(last->position_m.y()), colors[i],
                         bench::XmlEscape(r.vehicles[i].name));
    }
  }
  svg +=
      fmt::format("<rect class=\"gcs\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"8\" height=\"8\"><title>GCS</title></rect>\n",
                  sx(replay.gcs_position_m.x()) - 4, sy(replay.gcs_position_m.y()) - 4);
  const double bar_m = bench::NiceTickStep(span, 5);
  svg += fmt::format(
      "<line class=\"scale\" x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\"/><text x=\"{:.1f}\" "
      "y=\"{:.1f}\">{:g} m</text>\n</svg>\n",
      kMargin, height - 10, kMargin + bar_m * scale, height - 10, kMargin + bar_m * scale + 6, height - 6, bar_m);
  return svg;
}

}  // namespace

std::string ReportHtml(const sim::MissionResult& r, const sim::Replay& replay, const std::string& command) {
  const double percent = r.max_score > 0 ? 100.0 * r.score / r.max_score : 0.0;
  std::string html = HtmlPageHead(fmt::format("swarm-inspect: {} / {} / {}", r.scenario, r.fleet, r.strategy));
  html += fmt::format("<h1>{} / {} / {}</h1>\n", bench::XmlEscape(r.scenario), bench::XmlEscape(r.fleet),
                      bench::XmlEscape(r.strategy));
  html += fmt::format("<p class=\"muted\">time limit {:g} s, comm {}, seed {}, {} replay frames</p>\n", r.time_limit_s,
                      bench::XmlEscape(r.comm_mode), r.seed, replay.frames.size());
  html += "<h2>Result</h2>\n<table id=\"result\">\n";
  html += fmt::format("<tr><th>score</th><td id=\"score\" data-score=\"{:.17g}\">{:.1f}</td></tr>\n", r.score, r.score);
  html += fmt::format("<tr><th>max score</th><td id=\"max-score\">{:.0f}</td></tr>\n", r.max_score);
  html += fmt::format("<tr><th>percent</th><td id=\"percent\">{:.1f}%</td></tr>\n", percent);
  html += fmt::format("<tr><th>points detected</th><td>{}</td></tr>\n", r.points_detected);
  html += fmt::format("<tr><th>vehicles alive</th><td>{} of {}</td></tr>\n", r.vehicles_alive, r.vehicles.size());
  html += fmt::format("<tr><th>collisions</th><td>{}</td></tr>\n", r.collisions.size());
  html += fmt::format("<tr><th>communication</th><td>{:.1f} kB</td></tr>\n", static_cast<double>(r.comm_bytes) / 1e3);
  html += "</table>\n<h2>Vehicles</h2>\n<table id=\"vehicles\">\n";
  html +=
      "<tr><th>name</th><th class=\"text\">role</th><th>alive</th><th>distance (m)</th><th>own score</th><th>sent "
      "(kB)</th></tr>\n";
  const auto colors = VehicleColors(r);
  for (std::size_t i = 0; i < r.vehicles.size(); ++i) {
    const auto& v = r.vehicles[i];
    html += fmt::format(
        "<tr><td><span class=\"swatch\" style=\"background:{}\"></span>{}</td><td class=\"text\">{}</td>"
        "<td{}>{}</td><td>{:.0f}</td><td>{:.1f}</td><td>{:.1f}</td></tr>\n",
        colors[i], bench::XmlEscape(v.name), bench::XmlEscape(v.role), v.alive ? "" : " class=\"dead\"",
        v.alive ? "yes" : "no", v.distance_m, v.best_record_sum, static_cast<double>(v.comm_bytes_sent) / 1e3);
  }
  html += "</table>\n";
  const bool grounded = std::any_of(r.vehicles.begin(), r.vehicles.end(),
                                    [](const sim::VehicleResult& v) { return v.never_left_spawn(); });
  if (!r.collisions.empty() || !r.warnings.empty() || !r.planner_errors.empty() || grounded) {
    html += "<ul>\n";
    for (const auto& v : r.vehicles) {
      if (v.never_left_spawn()) html += "<li>never left its spawn: " + bench::XmlEscape(v.name) + "</li>\n";
    }
    for (const auto& e : r.planner_errors) {
      html += fmt::format("<li>planner error at {:.1f} s: {} threw: {}</li>\n", e.time_s, bench::XmlEscape(e.node),
                          bench::XmlEscape(e.what));
    }
    for (const auto& c : r.collisions) {
      html += fmt::format("<li>collision at {:.1f} s: {} hit {}</li>\n", c.time_s, bench::XmlEscape(c.vehicle),
                          bench::XmlEscape(c.other));
    }
    for (const auto& w : r.warnings) html += "<li>warning: " + bench::XmlEscape(w) + "</li>\n";
    html += "</ul>\n";
  }
  html += "<div class=\"plots\">\n<div><h2>Score vs time</h2>\n" +
          ScorePlotSvg({ScoreSeries(r.timeline, "GCS score")}, r.time_limit_s) + "</div>\n";
  html += "<div><h2>Trajectories (top-down, north up)</h2>\n" + TopDown(r, replay) + "</div>\n</div>\n";
  html += "<p class=\"muted\">Written by swarm-inspect " + bench::XmlEscape(command) +
          " --out; the interactive replay: swarm-inspect view RUN_DIR.</p>\n</body>\n</html>\n";
  return html;
}

}  // namespace si::cli
