// Time-history charts (render/chart.h): data map to the pixels the layout says, lines are drawn
// there in the series colour, text and legend appear, and a small chart matches its golden.
#include "rotorwake/render/chart.h"

#include <gtest/gtest.h>

#include <cmath>

#include "golden_image.h"
#include "test_canvas.h"

namespace rotorwake::render {
namespace {

using testing::MakeCanvas;

std::uint32_t HexAt(const Image& image, const Eigen::Vector2d& p) {
  const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
  const std::size_t i = (static_cast<std::size_t>(y) * image.width + x) * 4;
  return (std::uint32_t{image.rgba[i]} << 16) | (std::uint32_t{image.rgba[i + 1]} << 8) |
         image.rgba[i + 2];
}

Chart DiagonalChart() {
  Chart chart;
  chart.title = "C_T history";
  chart.x_label = "time [s]";
  chart.y_label = "C_T [-]";
  chart.x_min = 0.0;
  chart.x_max = 2.0;
  chart.y_min = 0.0;
  chart.y_max = 1.0;
  ChartSeries diagonal;
  diagonal.label = "main.CT";
  diagonal.x = {0.0, 2.0};
  diagonal.y = {0.0, 1.0};
  diagonal.color = ColorFromHex(0xd62728);
  diagonal.width_px = 4.0;
  chart.series.push_back(diagonal);
  chart.legend = false;
  return chart;
}

// Fixed axis ranges are kept exactly and ticks stay inside them; (0, 0) is the plot's
// bottom-left corner and (2, 1) its top-right.
TEST(Chart, LayoutMapsAxisEndsToPlotCorners) {
  const ChartGeometry g = LayoutChart(DiagonalChart(), ChartStyle{}, 800, 600);
  EXPECT_DOUBLE_EQ(g.ToPixel(0.0, 0.0).x(), g.plot_min_px.x());
  EXPECT_DOUBLE_EQ(g.ToPixel(0.0, 0.0).y(), g.plot_max_px.y());
  EXPECT_DOUBLE_EQ(g.ToPixel(2.0, 1.0).x(), g.plot_max_px.x());
  EXPECT_DOUBLE_EQ(g.ToPixel(2.0, 1.0).y(), g.plot_min_px.y());
  EXPECT_DOUBLE_EQ(g.x_ticks.values.front(), 0.0);
  EXPECT_DOUBLE_EQ(g.x_ticks.values.back(), 2.0);
}

// The line y = x/2 is drawn in its colour (#d62728, exact: 4 px wide line, pixel well inside)
// at the layout's pixels for x = 0.5, 1, 1.5, and a point 30 px off the line is background.
TEST(Chart, KnownLineLandsOnItsPixels) {
  auto canvas = MakeCanvas(800, 600);
  ASSERT_NE(canvas, nullptr);
  const Chart chart = DiagonalChart();
  DrawChart(chart, ChartStyle{}, canvas.get());
  Image image;
  ASSERT_TRUE(canvas->Render(&image).ok());
  const ChartGeometry g = LayoutChart(chart, ChartStyle{}, 800, 600);
  for (const double x : {0.3, 0.7, 1.3, 1.7}) {  // away from grid lines
    EXPECT_EQ(HexAt(image, g.ToPixel(x, x / 2)), 0xd62728u) << x;
    EXPECT_EQ(HexAt(image, g.ToPixel(x, x / 2) + Eigen::Vector2d(0, 30)), 0xffffffu) << x;
  }
  // Non-blank outside the plot: tick labels, axis labels, title.
  int ink = 0;
  for (int y = 0; y < 600; ++y) {
    for (int x = 0; x < static_cast<int>(g.plot_min_px.x()) - 2; ++x) {
      ink += HexAt(image, {x + 0.5, y + 0.5}) < 0x808080u ? 1 : 0;
    }
  }
  EXPECT_GT(ink, 200);
}

// A NaN splits a series: no ink at the gap's midpoint.
TEST(Chart, NanBreaksTheLine) {
  auto canvas = MakeCanvas(400, 300);
  ASSERT_NE(canvas, nullptr);
  Chart chart = DiagonalChart();
  chart.series[0].x = {0.0, 0.5, 1.0, 1.5, 2.0};
  chart.series[0].y = {0.5, 0.5, NAN, 0.5, 0.5};
  DrawChart(chart, ChartStyle{}, canvas.get());
  Image image;
  ASSERT_TRUE(canvas->Render(&image).ok());
  const ChartGeometry g = LayoutChart(chart, ChartStyle{}, 400, 300);
  EXPECT_EQ(HexAt(image, g.ToPixel(0.3, 0.5)), 0xd62728u);
  EXPECT_NE(HexAt(image, g.ToPixel(1.1, 0.5)), 0xd62728u);
}

// With a fixed y range of [0, 1], a series that shoots to y = 3 is cut at the frame: no pixel of
// its colour above the plot area, but ink just below the top edge where it leaves.
TEST(Chart, LinesAreClippedToFixedRanges) {
  auto canvas = MakeCanvas(400, 300);
  ASSERT_NE(canvas, nullptr);
  Chart chart = DiagonalChart();
  chart.series[0].x = {0.0, 1.0, 2.0};
  chart.series[0].y = {0.5, 3.0, 0.5};
  DrawChart(chart, ChartStyle{}, canvas.get());
  Image image;
  ASSERT_TRUE(canvas->Render(&image).ok());
  const ChartGeometry g = LayoutChart(chart, ChartStyle{}, 400, 300);
  int above = 0;
  for (int y = 0; y < static_cast<int>(g.plot_min_px.y()) - 3; ++y) {
    for (int x = 0; x < 400; ++x) above += HexAt(image, {x + 0.5, y + 0.5}) == 0xd62728u ? 1 : 0;
  }
  EXPECT_EQ(above, 0);
  // Where y = 0.5 + 2.5 x crosses y = 0.95 (x = 0.18), the line is inside the plot.
  EXPECT_EQ(HexAt(image, g.ToPixel(0.18, 0.95)), 0xd62728u);
}

// 160×120 chart of two series with a legend against tests/data/golden/chart_small.png.
TEST(Chart, SmallChartMatchesGolden) {
  auto canvas = MakeCanvas(160, 120);
  ASSERT_NE(canvas, nullptr);
  Chart chart;
  chart.title = "thrust";
  chart.x_label = "t [s]";
  chart.y_label = "C_T";
  ChartSeries a{"sin", {}, {}, std::nullopt, 2.5};
  ChartSeries b{"cos", {}, {}, std::nullopt, 2.5};
  for (int i = 0; i <= 60; ++i) {
    const double t = i * 0.05;
    a.x.push_back(t);
    a.y.push_back(std::sin(2.0 * t));
    b.x.push_back(t);
    b.y.push_back(std::cos(2.0 * t));
  }
  chart.series = {a, b};
  DrawChart(chart, ChartStyle{}, canvas.get());
  Image image;
  ASSERT_TRUE(canvas->Render(&image).ok());
  testing::ExpectMatchesGolden(image, "chart_small");
}

}  // namespace
}  // namespace rotorwake::render
