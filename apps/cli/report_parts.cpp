#include "report_parts.h"

#include <array>

namespace si::cli {
namespace {

constexpr std::array<const char*, 4> kExplorerColors = {"#1c7ed6", "#15aabf", "#4c6ef5", "#0b7285"};
constexpr std::array<const char*, 5> kPhotographerColors = {"#f76707", "#e64980", "#f59f00", "#ae3ec9", "#c92a2a"};

constexpr const char* kPageStyle =
    R"(body{font:14px/1.4 system-ui,sans-serif;margin:24px;color:#212529;max-width:1500px}
h1{font-size:20px;margin:0 0 4px}h2{font-size:16px;margin:24px 0 8px}
table{border-collapse:collapse}td,th{padding:3px 10px;border-bottom:1px solid #dee2e6;text-align:right}
th:first-child,td:first-child,.text{text-align:left}.muted{color:#868e96}
.plots{display:flex;flex-wrap:wrap;gap:24px}svg{background:#fff;border:1px solid #dee2e6}
svg text{font-size:11px;fill:#495057}
.mesh path{fill:#adb5bd;fill-opacity:.35;stroke:#868e96;stroke-width:.3}
.boxes polygon{fill:none;stroke:#495057;stroke-dasharray:4 3}.trail{fill:none;stroke-width:1.5;stroke-opacity:.85}
.gcs{fill:#212529}.scale{stroke:#212529;stroke-width:2}.swatch{display:inline-block;width:10px;height:10px;margin-right:6px}
.dead{color:#c92a2a;font-weight:600})";

}  // namespace

std::string HtmlPageHead(const std::string& title) {
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<title>" + bench::XmlEscape(title) + "</title>\n";
  html += std::string("<style>\n") + kPageStyle + "\n</style>\n</head>\n<body>\n";
  return html;
}

std::vector<std::string> RoleColors(const std::vector<std::string>& roles) {
  std::vector<std::string> colors;
  std::size_t e = 0;
  std::size_t p = 0;
  for (const auto& role : roles) {
    if (role == "explorer") {
      colors.emplace_back(kExplorerColors[e++ % kExplorerColors.size()]);
    } else {
      colors.emplace_back(kPhotographerColors[p++ % kPhotographerColors.size()]);
    }
  }
  return colors;
}

std::vector<std::string> VehicleColors(const sim::MissionResult& result) {
  std::vector<std::string> roles;
  for (const auto& v : result.vehicles) roles.push_back(v.role);
  return RoleColors(roles);
}

bench::Series ScoreSeries(const std::vector<std::pair<double, double>>& timeline, const std::string& label) {
  bench::Series score{label, {{0.0, 0.0}}};
  score.points.insert(score.points.end(), timeline.begin(), timeline.end());
  return score;
}

std::string ScorePlotSvg(const std::vector<bench::Series>& series, double x_max) {
  bench::PlotStyle style;
  style.id = "score-plot";
  style.standalone = false;
  style.legend = series.size() > 1;
  style.x_max = x_max;
  style.height_px = 320;
  return bench::LinePlotSvg("", "mission time (s)", "GCS score", series, style);
}

}  // namespace si::cli
