// Off-screen GL canvas (render/canvas.h): OSMesa GL 3.3 core context, 4× MSAA framebuffer,
// read-back orientation, thick lines and FreeType text. Exact expectations come from the
// geometry we draw (pixel centres at half-integers, GL rasterisation rules), tolerances stated
// per test.
#include "rotorwake/render/canvas.h"

#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "test_canvas.h"

namespace rotorwake::render {
namespace {

using testing::MakeCanvas;

std::array<int, 4> PixelAt(const Image& image, int x, int y) {
  const std::size_t i = (static_cast<std::size_t>(y) * image.width + x) * 4;
  return {image.rgba[i], image.rgba[i + 1], image.rgba[i + 2], image.rgba[i + 3]};
}

// Clear colour read back exactly (8-bit values of the colour), every pixel, alpha 255.
TEST(Canvas, OsMesaClearColourReadsBack) {
  auto canvas = MakeCanvas(64, 48, ColorFromHex(0x336699));
  ASSERT_NE(canvas, nullptr);
  EXPECT_NE(canvas->gl_description().find("Core"), std::string::npos) << canvas->gl_description();
  Image image;
  ASSERT_TRUE(canvas->Render(&image).ok());
  ASSERT_EQ(image.width, 64);
  ASSERT_EQ(image.height, 48);
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      ASSERT_EQ(PixelAt(image, x, y), (std::array<int, 4>{0x33, 0x66, 0x99, 255}));
    }
  }
}

// EGL (surfaceless/device): the same clear read back; skipped with the reason when this machine
// has no EGL display or device.
TEST(Canvas, EglClearColourReadsBackOrSkips) {
  CanvasOptions options;
  options.width_px = 32;
  options.height_px = 32;
  options.backend = GlBackend::kEgl;
  options.background = ColorFromHex(0x804020);
  std::unique_ptr<Canvas> canvas;
  const Status status = Canvas::Create(options, &canvas);
  if (status.code() == Status::Code::kUnavailable) GTEST_SKIP() << status.message();
  ASSERT_TRUE(status.ok()) << status.message();
  Image image;
  ASSERT_TRUE(canvas->Render(&image).ok());
  EXPECT_EQ(PixelAt(image, 5, 7), (std::array<int, 4>{0x80, 0x40, 0x20, 255}));
}

// Rows come back top first: a rectangle over the top 10 rows is black there and white below
// (a missing row flip would put it at the bottom).
TEST(Canvas, ReadBackIsTopRowFirst) {
  auto canvas = MakeCanvas(40, 30);
  ASSERT_NE(canvas, nullptr);
  canvas->FillRect({0, 0}, {40, 10}, kBlack);
  Image image;
  ASSERT_TRUE(canvas->Render(&image).ok());
  EXPECT_EQ(PixelAt(image, 20, 2)[0], 0);
  EXPECT_EQ(PixelAt(image, 20, 9)[0], 0);
  EXPECT_EQ(PixelAt(image, 20, 10)[0], 255);
  EXPECT_EQ(PixelAt(image, 20, 28)[0], 255);
}

// A 4 px wide horizontal line centred on y = 20 covers rows 18..21 fully (pixel centres
// 18.5…21.5 lie inside [18, 22]) and leaves rows 16 and 23 untouched; with 4× MSAA a line
// centred on y = 30.5 (half-pixel offset, edges at 28.5 and 32.5) gives half coverage on rows
// 28 and 32 (value 255 · (1 − 2/4) ± one sample).
TEST(Canvas, ThickLineCoversExpectedRowsWithAntiAliasedEdges) {
  auto canvas = MakeCanvas(80, 60);
  ASSERT_NE(canvas, nullptr);
  const std::vector<Eigen::Vector2d> line = {{10, 20}, {70, 20}};
  canvas->Polyline(line, 4.0, kBlack);
  const std::vector<Eigen::Vector2d> offset = {{10, 30.5}, {70, 30.5}};
  canvas->Polyline(offset, 4.0, kBlack);
  Image image;
  ASSERT_TRUE(canvas->Render(&image).ok());
  for (int y = 18; y <= 21; ++y) EXPECT_EQ(PixelAt(image, 40, y)[0], 0) << y;
  EXPECT_EQ(PixelAt(image, 40, 16)[0], 255);
  EXPECT_EQ(PixelAt(image, 40, 23)[0], 255);
  EXPECT_EQ(PixelAt(image, 5, 20)[0], 255);  // before the start point
  for (int y = 29; y <= 31; ++y) EXPECT_EQ(PixelAt(image, 40, y)[0], 0) << y;
  EXPECT_NEAR(PixelAt(image, 40, 28)[0], 128, 64);
  EXPECT_NEAR(PixelAt(image, 40, 32)[0], 128, 64);
}

// The scene layer is depth tested: a far (depth 0.5) red triangle drawn after a near (−0.5)
// blue one stays hidden where they overlap.
TEST(Canvas, SceneLayerIsDepthTested) {
  auto canvas = MakeCanvas(40, 40);
  ASSERT_NE(canvas, nullptr);
  const std::vector<Eigen::Vector3d> near = {{0, 0, -0.5}, {40, 0, -0.5}, {0, 40, -0.5}};
  const std::vector<Eigen::Vector3d> far = {{0, 0, 0.5}, {40, 0, 0.5}, {40, 40, 0.5}};
  canvas->SceneTriangles(near, ColorFromHex(0x0000ff));
  canvas->SceneTriangles(far, ColorFromHex(0xff0000));
  Image image;
  ASSERT_TRUE(canvas->Render(&image).ok());
  EXPECT_EQ(PixelAt(image, 20, 5), (std::array<int, 4>{0, 0, 255, 255}));   // both: near wins
  EXPECT_EQ(PixelAt(image, 35, 30), (std::array<int, 4>{255, 0, 0, 255}));  // far only
}

// A reused canvas starts each frame from a cleared depth buffer: a far triangle in frame 2
// where a near one was in frame 1 is drawn (it would be hidden if depth were kept).
TEST(Canvas, EachFrameClearsDepth) {
  auto canvas = MakeCanvas(40, 40);
  ASSERT_NE(canvas, nullptr);
  const std::vector<Eigen::Vector3d> near = {{0, 0, -0.5}, {40, 0, -0.5}, {0, 40, -0.5}};
  const std::vector<Eigen::Vector3d> far = {{0, 0, 0.5}, {40, 0, 0.5}, {0, 40, 0.5}};
  canvas->SceneTriangles(near, ColorFromHex(0x0000ff));
  Image image;
  ASSERT_TRUE(canvas->Render(&image).ok());
  canvas->Clear();
  canvas->SceneTriangles(far, ColorFromHex(0xff0000));
  ASSERT_TRUE(canvas->Render(&image).ok());
  EXPECT_EQ(PixelAt(image, 10, 10), (std::array<int, 4>{255, 0, 0, 255}));
}

// FreeType text: the advance of DejaVu Sans "Hg" at 40 px follows the font's hmtx (H 1548,
// g 1300 units of 2048 → 55.6 px; hinting rounds each advance to whole pixels, so ±1 px), and
// the ink lies inside the advance box between ascender and descender.
TEST(Canvas, TextInksWithinItsBox) {
  auto canvas = MakeCanvas(120, 80);
  ASSERT_NE(canvas, nullptr);
  const double width = canvas->TextWidthPx("Hg", 40.0);
  EXPECT_NEAR(width, 55.5, 1.0);
  TextStyle style;
  style.size_px = 40.0;
  canvas->Text("Hg", {10, 50}, style);
  Image image;
  ASSERT_TRUE(canvas->Render(&image).ok());
  int inked = 0;
  for (int y = 0; y < 80; ++y) {
    for (int x = 0; x < 120; ++x) {
      if (PixelAt(image, x, y)[0] < 128) {
        ++inked;
        EXPECT_GE(x, 10);
        EXPECT_LE(x, 10 + static_cast<int>(width) + 1);
        EXPECT_GE(y, 50 - 40);  // below the ascender
        EXPECT_LE(y, 50 + 12);  // above the descender of g
      }
    }
  }
  EXPECT_GT(inked, 150);  // an H stem alone is ~4 px × 29 px
}

}  // namespace
}  // namespace rotorwake::render
