#include "bench/svg_plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace si::bench {
namespace {

constexpr double kWidth = 720;
constexpr double kHeight = 440;
constexpr double kLeft = 70;
constexpr double kRight = 180;  // legend
constexpr double kTop = 40;
constexpr double kBottom = 55;
constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                    "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

std::string Header(const std::string& title) {
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"{0}\" height=\"{1}\" fill=\"white\"/>\n"
      "<text x=\"{2}\" y=\"22\" font-size=\"15\" text-anchor=\"middle\">{3}</text>\n",
      kWidth, kHeight, (kLeft + kWidth - kRight) / 2, XmlEscape(title));
}

std::string Axes(double x_max, double y_max, const std::string& x_label, const std::string& y_label, bool x_ticks) {
  const double pw = kWidth - kLeft - kRight;
  const double ph = kHeight - kTop - kBottom;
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
  out += fmt::format("<text x=\"{0}\" y=\"{1}\" text-anchor=\"middle\">{2}</text>\n", kLeft + pw / 2, kHeight - 12,
                     XmlEscape(x_label));
  out += fmt::format("<text x=\"16\" y=\"{0}\" text-anchor=\"middle\" transform=\"rotate(-90 16 {0})\">{1}</text>\n",
                     kTop + ph / 2, XmlEscape(y_label));
  return out;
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
                        const std::vector<Series>& series) {
  double x_max = 0.0;
  double y_max = 0.0;
  for (const auto& s : series) {
    for (const auto& [x, y] : s.points) {
      if (std::isfinite(x)) x_max = std::max(x_max, x);
      if (std::isfinite(y)) y_max = std::max(y_max, y);
    }
  }
  if (!(x_max > 0)) x_max = 1.0;
  y_max = y_max > 0 ? NiceTickStep(y_max * 1.05, 5) * std::ceil(y_max * 1.05 / NiceTickStep(y_max * 1.05, 5)) : 1.0;
  const double pw = kWidth - kLeft - kRight;
  const double ph = kHeight - kTop - kBottom;
  std::string out = Header(title) + Axes(x_max, y_max, x_label, y_label, true);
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
    const double ly = kTop + 10 + 20.0 * static_cast<double>(i);
    out += fmt::format(
        "<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"{3}\" stroke-width=\"3\"/><text x=\"{4}\" "
        "y=\"{5}\">{6}</text>\n",
        kWidth - kRight + 12, ly, kWidth - kRight + 36, colour, kWidth - kRight + 42, ly + 4,
        XmlEscape(series[i].label));
  }
  return out + "</svg>\n";
}

std::string BarChartSvg(const std::string& title, const std::string& y_label, const std::vector<Bar>& bars) {
  double y_max = 0.0;
  for (const auto& b : bars) {
    if (std::isfinite(b.value)) y_max = std::max(y_max, b.value);
  }
  y_max = y_max > 0 ? NiceTickStep(y_max * 1.05, 5) * std::ceil(y_max * 1.05 / NiceTickStep(y_max * 1.05, 5)) : 1.0;
  const double pw = kWidth - kLeft - kRight;
  const double ph = kHeight - kTop - kBottom;
  std::string out = Header(title) + Axes(1.0, y_max, "", y_label, false);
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
