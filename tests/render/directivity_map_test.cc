// BVI directivity maps (render/directivity_map.h, seed figs. 4.1, 4.12): markers land where the
// layout's mapping says (hub x aft → down, y starboard → right, seed orientation of
// disk_map.h), filled for supersonic and open for subsonic sources; the focusing background
// is the colour map mixed with white; a small golden (tests/data/golden/directivity_small.png).
#include "rotorwake/render/directivity_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "golden_image.h"

namespace rotorwake::render {
namespace {

struct Rgb {
  int r, g, b;
};

Rgb At(const Image& image, const Eigen::Vector2d& p) {
  const std::size_t i = (static_cast<std::size_t>(std::floor(p.y())) * image.width +
                         static_cast<std::size_t>(std::floor(p.x()))) *
                        4;
  return {image.rgba[i], image.rgba[i + 1], image.rgba[i + 2]};
}

// The darkest pixel (smallest r + g + b) within ±1 px: thin anti-aliased strokes straddle pixels.
Rgb Darkest(const Image& image, const Eigen::Vector2d& p) {
  Rgb best = At(image, p);
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const Rgb c = At(image, p + Eigen::Vector2d(dx, dy));
      if (c.r + c.g + c.b < best.r + best.g + best.b) best = c;
    }
  }
  return best;
}

Image Render(const DirectivityMap& map, int width_px, int height_px) {
  CanvasOptions options;
  options.width_px = width_px;
  options.height_px = height_px;
  std::unique_ptr<Canvas> canvas;
  EXPECT_TRUE(Canvas::Create(options, &canvas).ok());
  Image image;
  if (!canvas) return image;
  DrawDirectivityMap(map, canvas.get());
  EXPECT_TRUE(canvas->Render(&image).ok());
  return image;
}

// R = 2 m; a 10 × 10 grid of 1 m cells over ±5 m with one cell of 3 lines and one of 1 line;
// a supersonic BVI on the advancing (starboard) side and a subsonic one aft; two lines.
DirectivityMap SyntheticMap() {
  DirectivityMap map;
  map.radius_m = 2.0;
  map.title = "directivity";
  map.time_s = 0.25;
  map.rev = 1.5;
  map.bvis = {{{0.0, 1.5}, true}, {{1.2, 0.0}, false}};
  map.lines = {{0, {{-4.0, -4.0}, {4.0, 4.0}}}, {1, {{-4.0, 3.0}, {-1.0, 4.5}, {3.0, 3.0}}}};
  map.focus.x0_m = -5.0;
  map.focus.y0_m = -5.0;
  map.focus.cell_m = 1.0;
  map.focus.cells_x = 10;
  map.focus.cells_y = 10;
  map.focus.count.assign(100, 0.0);
  map.focus.count[7 * 10 + 2] = 3.0;  // ix 2, iy 7: x ∈ [−3, −2], y ∈ [2, 3]
  map.focus.count[1 * 10 + 8] = 1.0;  // ix 8, iy 1: x ∈ [3, 4], y ∈ [−4, −3]
  return map;
}

// Analytic mapping: the hub at the layout centre, x aft down and y starboard right at
// px_per_m = half the plot square / the grid's half width (5 m).
TEST(DirectivityMap, LayoutMapsHubFrameToScreen) {
  const DirectivityMap map = SyntheticMap();
  const DirectivityGeometry g = LayoutDirectivityMap(map, 400, 300);
  const double half_px = 0.38 * std::min(0.85 * 400, 300.0);
  EXPECT_NEAR(g.px_per_m, half_px / 5.0, 1e-12);
  const Eigen::Vector2d aft = g.ToPixel({1.0, 0.0}), starboard = g.ToPixel({0.0, 1.0});
  EXPECT_NEAR(aft.x(), g.centre_px.x(), 1e-12);
  EXPECT_NEAR(aft.y(), g.centre_px.y() + g.px_per_m, 1e-12);  // aft (ψ = 0) is down
  EXPECT_NEAR(starboard.x(), g.centre_px.x() + g.px_per_m, 1e-12);
  EXPECT_NEAR(starboard.y(), g.centre_px.y(), 1e-12);
  DirectivityMap fixed = map;
  fixed.view_half_width_m = 2.5;
  EXPECT_NEAR(LayoutDirectivityMap(fixed, 400, 300).px_per_m, half_px / 2.5, 1e-12);
}

// Pixels: the supersonic marker's centre is black, the subsonic one's centre white with a dark
// ring one marker radius out (3 px at 300 px height; the darkest pixel within ±1 px, as the
// 1 px ring is anti-aliased). Tolerance: a 1 px offset from the centre stays inside the marker.
TEST(DirectivityMap, MarkersRenderWhereTheMappingSays) {
  const DirectivityMap map = SyntheticMap();
  const Image image = Render(map, 400, 300);
  ASSERT_EQ(image.width, 400);
  const DirectivityGeometry g = LayoutDirectivityMap(map, 400, 300);
  const Eigen::Vector2d filled = g.ToPixel(map.bvis[0].position_m);
  const Eigen::Vector2d open = g.ToPixel(map.bvis[1].position_m);
  for (const Eigen::Vector2d& d : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.0, 1.0)}) {
    const Rgb c = At(image, filled + d);
    EXPECT_LT(c.r + c.g + c.b, 3 * 40) << "filled marker at " << filled.transpose();
    const Rgb o = At(image, open + d);
    EXPECT_GT(o.r + o.g + o.b, 3 * 215) << "open marker centre at " << open.transpose();
  }
  const Rgb ring = Darkest(image, open + Eigen::Vector2d(3.0, 0.0));
  EXPECT_LT(ring.r + ring.g + ring.b, 3 * 160) << "open marker ring";
  // Far from both markers, inside the disk and off every line: background white.
  const Rgb empty = At(image, g.ToPixel({-0.5, -1.0}));
  EXPECT_GT(empty.r + empty.g + empty.b, 3 * 245);
}

// The cell with the grid's largest count shows the map's top colour mixed 45 % into white,
// the 1-line cell a third up the map (viridis at t = 1/3, range [0, 3]): ±2 counts for
// 8-bit rounding of the mix.
TEST(DirectivityMap, FocusBackgroundIsTheLightenedColourMap) {
  const DirectivityMap map = SyntheticMap();
  const Image image = Render(map, 400, 300);
  ASSERT_EQ(image.width, 400);
  const DirectivityGeometry g = LayoutDirectivityMap(map, 400, 300);
  for (const auto& [centre, t] : {std::pair{Eigen::Vector2d(-2.5, 2.5), 1.0},
                                  std::pair{Eigen::Vector2d(3.5, -3.5), 1.0 / 3.0}}) {
    const Color c = map.colormap.At(t);
    const Rgb expected = {static_cast<int>(std::lround(255 * (0.55 + 0.45 * c.r))),
                          static_cast<int>(std::lround(255 * (0.55 + 0.45 * c.g))),
                          static_cast<int>(std::lround(255 * (0.55 + 0.45 * c.b)))};
    const Rgb got = At(image, g.ToPixel(centre));
    EXPECT_NEAR(got.r, expected.r, 2) << t;
    EXPECT_NEAR(got.g, expected.g, 2) << t;
    EXPECT_NEAR(got.b, expected.b, 2) << t;
  }
}

// Acoustic lines are clipped to the plot square: a line running far outside leaves the margin
// white (the white overlay mask), and its inside part is drawn in the source's colour (the
// darkest pixel within ±1 px of the 1 px line).
TEST(DirectivityMap, AcousticLinesAreClippedToThePlot) {
  DirectivityMap map = SyntheticMap();
  map.bvis.clear();
  map.focus.count.assign(100, 0.0);
  map.lines = {{2, {{0.0, -40.0}, {0.0, 40.0}}}};  // along y through the hub, 8× the view
  const Image image = Render(map, 400, 300);
  ASSERT_EQ(image.width, 400);
  const DirectivityGeometry g = LayoutDirectivityMap(map, 400, 300);
  const Rgb inside = Darkest(image, g.ToPixel({0.0, -3.5}));
  // tab10 green #2ca02c; the 1 px line covers about half a pixel, so its colour shows as green
  // dominance over white (g − r = g − b = 116 at full coverage), not as the exact value.
  EXPECT_EQ(HexFromColor(SourceColor(2)), 0x2ca02cu);
  EXPECT_GT(inside.g - inside.r, 30);
  EXPECT_GT(inside.g - inside.b, 30);
  const Rgb outside = At(image, {g.max_px.x() + 25.0, g.centre_px.y()});  // right margin
  EXPECT_GT(outside.r + outside.g + outside.b, 3 * 245);
}

// 240×180 figure of the synthetic map against the golden (tolerances in golden_image.h).
TEST(DirectivityMap, SmallMapMatchesGolden) {
  testing::ExpectMatchesGolden(Render(SyntheticMap(), 240, 180), "directivity_small");
}

}  // namespace
}  // namespace rotorwake::render
