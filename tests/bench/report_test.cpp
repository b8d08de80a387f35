// Outcomes, curves (time to 50% / 80% of the best), the CSV and the SVG plots, on hand-made results.

#include "bench/report.h"

#include <gtest/gtest.h>

#include <fstream>

#include "bench/svg_plot.h"
#include "bench/trial_result.h"
#include "core/file.h"
#include "test_util.h"

namespace si::bench {
namespace {

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}

TrialOutcome Ok(const std::string& strategy, std::vector<std::pair<double, double>> timeline) {
  TrialOutcome o;
  o.trial.experiment = "e";
  o.trial.id = "t-" + strategy;
  o.trial.strategy = strategy;
  o.trial.fleet = "1E0P";
  o.status = TrialStatus::kOk;
  o.timeline = std::move(timeline);
  o.score = o.timeline.back().second;
  o.max_score = 200.0;
  o.json = "{}";
  return o;
}

TEST(ReportTest, TimesToHalfAndEightyPercentOfTheBest) {
  // Best final score 100 (a); 50 is reached by a at t = 2, by b at t = 3; 80 by a at t = 3, b never.
  const std::vector<TrialOutcome> outcomes = {Ok("a", {{0, 0}, {1, 10}, {2, 50}, {3, 90}, {4, 100}}),
                                              Ok("b", {{0, 0}, {1, 20}, {2, 40}, {3, 60}, {4, 70}})};
  const auto curves = Curves(outcomes);
  ASSERT_EQ(curves.size(), 2u);
  EXPECT_EQ(curves[0].label, "a");
  EXPECT_DOUBLE_EQ(curves[0].final_score, 100.0);
  EXPECT_EQ(curves[0].t50_s, 2.0);
  EXPECT_EQ(curves[0].t80_s, 3.0);
  EXPECT_EQ(curves[1].t50_s, 3.0);
  EXPECT_FALSE(curves[1].t80_s.has_value());
  const std::string md = ComparisonMarkdown(curves);
  EXPECT_NE(md.find("| e | b | 1 | 70.0 | 35.0% | 3 s | never |"), std::string::npos) << md;
}

TEST(ReportTest, SeedsAreAveragedIntoOneCurve) {
  std::vector<TrialOutcome> outcomes = {Ok("a", {{0, 0}, {1, 10}}), Ok("a", {{0, 0}, {1, 30}})};
  outcomes[1].trial.seed = 1;
  const auto curves = Curves(outcomes);
  ASSERT_EQ(curves.size(), 1u);
  EXPECT_EQ(curves[0].trials, 2);
  EXPECT_DOUBLE_EQ(curves[0].mean_timeline[1].second, 20.0);
}

TEST(ReportTest, FilesAreWrittenWithFailuresRecorded) {
  testing::TempDir dir;
  std::vector<TrialOutcome> outcomes = {Ok("a", {{0, 0}, {1, 10}}), Ok("b", {{0, 0}, {1, 5}})};
  TrialOutcome failed;
  failed.trial = outcomes[1].trial;
  failed.trial.id = "t-c";
  failed.trial.strategy = "c";
  failed.status = TrialStatus::kFailed;
  failed.error = "exit code 1: boom, twice";
  failed.json = FailureJson(failed.trial, failed.error);
  outcomes.push_back(failed);
  ASSERT_TRUE(WriteReport(outcomes, dir.path()).ok());
  auto csv = ReadFile(dir / "summary.csv");
  ASSERT_TRUE(csv.ok());
  EXPECT_EQ(Count(*csv, "\n"), 4u);
  EXPECT_NE(csv->find("t-c,e,,0,1E0P,c,0,0,failed,,,,,,,,,,,,,,,\"exit code 1: boom, twice\""), std::string::npos)
      << *csv;
  auto jsonl = ReadFile(dir / "trials.jsonl");
  ASSERT_TRUE(jsonl.ok());
  EXPECT_EQ(Count(*jsonl, "\n"), 3u);
  EXPECT_NE(jsonl->find("\"status\":\"failed\""), std::string::npos);
  auto svg = ReadFile(dir / "score_vs_time_e.svg");
  ASSERT_TRUE(svg.ok());
  EXPECT_EQ(Count(*svg, "<polyline class=\"curve\""), 3u);  // a, b and the failed c (empty)
  EXPECT_EQ(svg->rfind("</svg>\n"), svg->size() - 7);
}

TEST(SvgTest, LinePlotHasOneCurvePerSeriesAndEscapesLabels) {
  const std::string svg = LinePlotSvg("t <1>", "x", "y", {{"a&b", {{0, 0}, {10, 5}}}, {"c", {{0, 1}, {10, 2}}}});
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_EQ(Count(svg, "<polyline class=\"curve\""), 2u);
  EXPECT_NE(svg.find("a&amp;b"), std::string::npos);
  EXPECT_NE(svg.find("t &lt;1&gt;"), std::string::npos);
  // x = 10 maps to the right end of the plot area (720 - 180), y = 0 to its bottom (440 - 55).
  EXPECT_NE(svg.find("points=\"70.0,385.0 540.0,"), std::string::npos) << svg;
  const std::string bars = BarChartSvg("b", "score", {{"1E0P", 10}, {"2E3P", 20}});
  EXPECT_EQ(Count(bars, "<rect class=\"bar\""), 2u);
}

TEST(SvgTest, AnEmbeddedPlotHasItsIdNoNamespaceNoLegendAndItsOwnXRange) {
  PlotStyle style;
  style.id = "score-plot";
  style.standalone = false;
  style.legend = false;
  style.x_max = 20.0;
  style.height_px = 300;
  const std::string svg = LinePlotSvg("", "t", "score", {{"only", {{0, 0}, {10, 5}}}}, style);
  EXPECT_EQ(svg.rfind("<svg id=\"score-plot\" width=\"720\" height=\"300\"", 0), 0u) << svg;
  EXPECT_NE(svg.find("aria-label=\"score versus t\""), std::string::npos);  // named for screen readers
  EXPECT_EQ(svg.find("http://"), std::string::npos);
  EXPECT_EQ(svg.find(">only<"), std::string::npos);  // no legend entry
  // Without a legend the plot area runs to 720 - 20; x = 10 is half of x_max = 20: 70 + 630 / 2.
  // y = 5 on an axis to 6 (5.25 with 5% headroom, rounded up to a multiple of the step, 2):
  // 40 + 205 * (1 - 5 / 6).
  EXPECT_NE(svg.find("points=\"70.0,245.0 385.0,74.2\""), std::string::npos) << svg;
}

}  // namespace
}  // namespace si::bench
