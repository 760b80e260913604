// Colour maps (render/colormap.h) against their published values, and the colour bar drawer
// mapping values to those colours on screen. Sources: matplotlib's viridis/cividis tables
// (viridis endpoints #440154 and #fde725, t = 0.5 → entry 128 = #21918c, as
// matplotlib.colors.to_hex(viridis(0.5)) prints); ColorBrewer RdBu (11 classes).
#include "rotorwake/render/colormap.h"

#include <gtest/gtest.h>

#include "rotorwake/render/colorbar.h"

namespace rotorwake::render {
namespace {

// Exact to the 8-bit hex value (tolerance 0: these are table entries, not fits).
TEST(Colormap, ViridisEndpointsAndMidpoint) {
  const Colormap viridis(ColormapName::kViridis);
  EXPECT_EQ(HexFromColor(viridis.At(0.0)), 0x440154u);
  EXPECT_EQ(HexFromColor(viridis.At(0.5)), 0x21918cu);
  EXPECT_EQ(HexFromColor(viridis.At(1.0)), 0xfde725u);
  EXPECT_EQ(HexFromColor(viridis.Map(15.0, 10.0, 20.0)), 0x21918cu);
  EXPECT_EQ(HexFromColor(viridis.At(-3.0)), 0x440154u);  // clamped
}

// cividis published endpoints (Nuñez et al. 2018 table, matplotlib): #00224e and #fee838.
TEST(Colormap, CividisEndpoints) {
  const Colormap cividis(ColormapName::kCividis);
  EXPECT_EQ(HexFromColor(cividis.At(0.0)), 0x00224eu);
  EXPECT_EQ(HexFromColor(cividis.At(1.0)), 0xfee838u);
}

// RdBu_r: dark blue #053061 at 0, ColorBrewer's neutral #f7f7f7 at the centre knot, dark red
// #67001f at 1. Entry 128 sits 0.02 of a class past the centre, so it is within 2 counts.
TEST(Colormap, DivergingRdBuReversed) {
  const Colormap map(ColormapName::kRdBuReversed);
  EXPECT_EQ(HexFromColor(map.At(0.0)), 0x053061u);
  EXPECT_EQ(HexFromColor(map.At(1.0)), 0x67001fu);
  const Color mid = map.At(0.5);
  EXPECT_NEAR(mid.r * 255, 0xf7, 2.0);
  EXPECT_NEAR(mid.g * 255, 0xf7, 2.0);
  EXPECT_NEAR(mid.b * 255, 0xf7, 2.0);
}

TEST(Colormap, NamesRoundTrip) {
  for (const ColormapName name :
       {ColormapName::kViridis, ColormapName::kCividis, ColormapName::kRdBuReversed}) {
    EXPECT_EQ(ParseColormapName(ColormapNameString(name)), name);
  }
  EXPECT_FALSE(ParseColormapName("jet").has_value());
}

// The colour bar on screen: the bottom band is the colour of min, the top band of max, the
// middle of (min + max)/2 — read from the rendered pixels (exact 8-bit values: opaque quads
// fully covering the sampled pixels).
TEST(Colorbar, ValuesMapToTheirColoursOnScreen) {
  CanvasOptions options;
  options.width_px = 200;
  options.height_px = 600;
  std::unique_ptr<Canvas> canvas;
  ASSERT_TRUE(Canvas::Create(options, &canvas).ok());
  ColorbarSpec spec;
  spec.min = 0.0;
  spec.max = 720.0;
  spec.label = "age [deg]";
  spec.origin_px = {40.0, 50.0};
  spec.width_px = 30.0;
  spec.length_px = 512.0;  // 2 px a band
  DrawColorbar(spec, canvas.get());
  Image image;
  ASSERT_TRUE(canvas->Render(&image).ok());
  const auto hex_at = [&](int x, int y) {
    const std::size_t i = (static_cast<std::size_t>(y) * image.width + x) * 4;
    return (std::uint32_t{image.rgba[i]} << 16) | (std::uint32_t{image.rgba[i + 1]} << 8) |
           image.rgba[i + 2];
  };
  // Bands are 2 rows; the outer row of the end bands carries the 1.5 px frame, so read the inner.
  EXPECT_EQ(hex_at(55, 50 + 510), 0x440154u);  // bottom band: value 0
  EXPECT_EQ(hex_at(55, 50 + 1), 0xfde725u);    // top band: value 720
  // Value 360 = t 0.5 → band 128, rows 512 − 2·129 … 512 − 2·128 − 1 from the top.
  EXPECT_EQ(hex_at(55, 50 + 512 - 2 * 128 - 1), 0x21918cu);
  // Tick labels are drawn to the right of the bar.
  int ink = 0;
  for (int y = 40; y < 570; ++y) {
    for (int x = 80; x < 200; ++x) ink += hex_at(x, y) < 0x808080u ? 1 : 0;
  }
  EXPECT_GT(ink, 100);
}

}  // namespace
}  // namespace rotorwake::render
