#include "bench/svg_plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace si::bench {
namespace {

constexpr double kWidth = 720;
constexpr double kLeft = 70;
constexpr double kLegend = 180;  // the right margin with a legend
constexpr double kNoLegend = 20;
constexpr double kTop = 40;
constexpr double kBottom = 55;
constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                    "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

// The plot area inside the margins.
struct Frame {
  double height = 440;
  double right = kLegend;
  [[nodiscard]] double pw() const { return kWidth - kLeft - right; }
  [[nodiscard]] double ph() const { return height - kTop - kBottom; }
};

// `label` names the plot for screen readers.
std::string Header(const std::string& title, const std::string& label, const Frame& f, const PlotStyle& style) {
  std::string out = "<svg";
  if (!style.id.empty()) out += fmt::format(" id=\"{}\"", XmlEscape(style.id));
  if (style.standalone) out += " xmlns=\"http://www.w3.org/2000/svg\"";
  out += fmt::format(" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" role=\"img\" aria-label=\"{2}\"", kWidth,
                     f.height, XmlEscape(label));
  if (style.standalone) out += " font-family=\"sans-serif\" font-size=\"12\"";
  out += ">\n";
  if (style.standalone) out += fmt::format("<rect width=\"{0}\" height=\"{1}\" fill=\"white\"/>\n", kWidth, f.height);
  if (!title.empty()) {
    out += fmt::format("<text x=\"{0}\" y=\"22\" font-size=\"15\" text-anchor=\"middle\">{1}</text>\n",
                       (kLeft + kWidth - f.right) / 2, XmlEscape(title));
  }
  return out;
}

std::string Axes(const Frame& f, double x_max, double y_max, const std::string& x_label, const std::string& y_label,
                 bool x_ticks) {
  const double pw = f.pw();
  const double ph = f.ph();
  std::string out = fmt::format(
      "<g class=\"axes\" stroke=\"black\" fill=\"none\"><line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\"/>"
      "<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{3}\"/></g>\n",
      kLeft, kTop + ph, kLeft + pw, kTop);
  const double ys = NiceTickStep(y_max, 5);
  for (double y = 0; y <= y_max * 1.0001; y += ys) {
    const double py = kTop + ph - y / y_max * ph;
    out += fmt::format(
        "<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"#ddd\"/><text x=\"{3}\" y=\"{4:.1f}\" "
        "text-anchor=\"end\">{5:g}</text>\n",
        kLeft, py, kLeft + pw, kLeft - 5, py + 4, y);
  }
  if (x_ticks) {
    const double xs = NiceTickStep(x_max, 6);
    for (double x = 0; x <= x_max * 1.0001; x += xs) {
      const double px = kLeft + x / x_max * pw;
      out += fmt::format("<text x=\"{0:.1f}\" y=\"{1}\" text-anchor=\"middle\">{2:g}</text>\n", px, kTop + ph + 16, x);
    }
  }
  out += fmt::format("<text x=\"{0}\" y=\"{1}\" text-anchor=\"middle\">{2}</text>\n", kLeft + pw / 2, f.height - 12,
                     XmlEscape(x_label));
  out += fmt::format("<text x=\"16\" y=\"{0}\" text-anchor=\"middle\" transform=\"rotate(-90 16 {0})\">{1}</text>\n",
                     kTop + ph / 2, XmlEscape(y_label));
  return out;
}

// A nice round top for an axis showing values up to `max` (with 5% headroom); 1 when max <= 0.
double AxisTop(double max) {
  if (!(max > 0)) return 1.0;
  const double step = NiceTickStep(max * 1.05, 5);
  return step * std::ceil(max * 1.05 / step);
}

}  // namespace

double NiceTickStep(double max, int count) {
  if (!(max > 0)) return 1.0;
  const double raw = max / count;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10 * p;
}

std::string XmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string LinePlotSvg(const std::string& title, const std::string& x_label, const std::string& y_label,
                        const std::vector<Series>& series, const PlotStyle& style) {
  double x_max = std::isfinite(style.x_max) ? std::max(0.0, style.x_max) : 0.0;
  double y_max = 0.0;
  for (const auto& s : series) {
    for (const auto& [x, y] : s.points) {
      if (std::isfinite(x)) x_max = std::max(x_max, x);
      if (std::isfinite(y)) y_max = std::max(y_max, y);
    }
  }
  if (!(x_max > 0)) x_max = 1.0;
  y_max = AxisTop(y_max);
  const Frame f{std::isfinite(style.height_px) && style.height_px > kTop + kBottom + 10 ? style.height_px : 440,
                style.legend ? kLegend : kNoLegend};
  const double pw = f.pw();
  const double ph = f.ph();
  const std::string label = title.empty() ? y_label + " versus " + x_label : title;
  std::string out = Header(title, label, f, style) + Axes(f, x_max, y_max, x_label, y_label, true);
  for (std::size_t i = 0; i < series.size(); ++i) {
    const char* colour = kColours[i % std::size(kColours)];
    std::string points;
    for (const auto& [x, y] : series[i].points) {
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      points += fmt::format("{:.1f},{:.1f} ", kLeft + x / x_max * pw, kTop + ph - y / y_max * ph);
    }
    if (!points.empty()) points.pop_back();
    out += fmt::format(
        "<polyline class=\"curve\" data-label=\"{0}\" fill=\"none\" stroke=\"{1}\" stroke-width=\"2\" "
        "points=\"{2}\"/>\n",
        XmlEscape(series[i].label), colour, points);
    if (!style.legend) continue;
    const double ly = kTop + 10 + 20.0 * static_cast<double>(i);
    out += fmt::format(
        "<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"{3}\" stroke-width=\"3\"/><text x=\"{4}\" "
        "y=\"{5}\">{6}</text>\n",
        kWidth - kLegend + 12, ly, kWidth - kLegend + 36, colour, kWidth - kLegend + 42, ly + 4,
        XmlEscape(series[i].label));
  }
  return out + "</svg>\n";
}

std::string BarChartSvg(const std::string& title, const std::string& y_label, const std::vector<Bar>& bars) {
  double y_max = 0.0;
  for (const auto& b : bars) {
    if (std::isfinite(b.value)) y_max = std::max(y_max, b.value);
  }
  y_max = AxisTop(y_max);
  const Frame f;
  const double pw = f.pw();
  const double ph = f.ph();
  std::string out = Header(title, title, f, PlotStyle{}) + Axes(f, 1.0, y_max, "", y_label, false);
  const double slot = bars.empty() ? pw : pw / static_cast<double>(bars.size());
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const double v = std::isfinite(bars[i].value) ? std::max(0.0, bars[i].value) : 0.0;
    const double h = v / y_max * ph;
    const double x = kLeft + slot * static_cast<double>(i) + slot * 0.15;
    out += fmt::format(
        "<rect class=\"bar\" data-label=\"{0}\" x=\"{1:.1f}\" y=\"{2:.1f}\" width=\"{3:.1f}\" height=\"{4:.1f}\" "
        "fill=\"{5}\"/>\n<text x=\"{6:.1f}\" y=\"{7:.1f}\" text-anchor=\"middle\">{0}</text>\n"
        "<text x=\"{6:.1f}\" y=\"{8:.1f}\" text-anchor=\"middle\">{9:.0f}</text>\n",
        XmlEscape(bars[i].label), x, kTop + ph - h, slot * 0.7, h, kColours[0], x + slot * 0.35, kTop + ph + 16,
        kTop + ph - h - 4, v);
  }
  return out + "</svg>\n";
}

}  // namespace si::bench
