// Isolines of rotor-disk maps (render/disk_map.h): marching squares over the polar (ψ, r/R) grid.
// Source: a field f = r/R has the circles r/R = level as its contours, exactly for linear
// interpolation between cell centres (it is linear in r). Pixel check: dark lines cross a radial
// ray at level · radius_px (± 1.5 px: line width and rasterisation), one per colour-bar tick.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "golden_image.h"
#include "rotorwake/render/disk_map.h"
#include "rotorwake/render/ticks.h"

namespace rotorwake::render {
namespace {

// f = r/R on 36 azimuths × 10 radii (0.05 … 0.95), colour range [0.05, 0.95] (not symmetric).
DiskMap RadiusMap() {
  DiskMap map;
  for (int i = 0; i < 36; ++i) map.psi_deg.push_back(10.0 * i);
  for (int j = 0; j < 10; ++j) map.r_R.push_back(0.05 + 0.1 * j);
  for (std::size_t i = 0; i < map.psi_deg.size(); ++i) {
    for (const double r : map.r_R) map.values.push_back(r);
  }
  map.symmetric_range = false;
  map.title = "f = r/R";
  map.label = "r/R [-]";
  return map;
}

TEST(DiskMapIsoline, RadiusFieldGivesCircles) {
  const DiskMap map = RadiusMap();
  for (const double level : {0.2, 0.43, 0.8}) {
    const auto segments = DiskMapIsoline(map, level);
    ASSERT_EQ(segments.size(), 36u) << level;  // one per cell column round the disk
    double covered_deg = 0.0;
    for (const auto& seg : segments) {
      EXPECT_NEAR(seg[0].y(), level, 1e-12);
      EXPECT_NEAR(seg[1].y(), level, 1e-12);
      covered_deg += std::abs(seg[1].x() - seg[0].x());
    }
    EXPECT_NEAR(covered_deg, 360.0, 1e-9) << level;  // closed round the disk
  }
  EXPECT_TRUE(DiskMapIsoline(map, 0.99).empty());  // beyond the outermost centre
}

// Luminance dips (darker than the pixels 4 px either side by > 20 counts) along the ray at
// ψ = 45° and 225° sit at the tick radii, one per tick.
TEST(DiskMapIsoline, DrawnAtTheColourBarTicks) {
  CanvasOptions options;
  options.width_px = 800;
  options.height_px = 600;
  std::unique_ptr<Canvas> canvas;
  ASSERT_TRUE(Canvas::Create(options, &canvas).ok());
  const DiskMap map = RadiusMap();
  DrawDiskMap(map, canvas.get());
  Image image;
  ASSERT_TRUE(canvas->Render(&image).ok());
  const DiskMapGeometry g = LayoutDiskMap(800, 600);
  int decimals = 0;
  const std::vector<double> ticks = TicksWithin(0.05, 0.95, 6, &decimals);  // the bar's ticks
  ASSERT_GE(ticks.size(), 3u);
  const auto luminance = [&](double psi, double r_px) {
    const Eigen::Vector2d p = g.ToPixel(psi, r_px / g.radius_px, 1.0);
    const std::size_t i =
        (static_cast<std::size_t>(p.y()) * image.width + static_cast<std::size_t>(p.x())) * 4;
    return 0.299 * image.rgba[i] + 0.587 * image.rgba[i + 1] + 0.114 * image.rgba[i + 2];
  };
  for (const double psi : {45.0, 225.0}) {
    std::vector<double> dips;
    for (double r = 0.1 * g.radius_px; r < 0.93 * g.radius_px; r += 0.25) {
      const double here = luminance(psi, r);
      if (here < luminance(psi, r - 4.0) - 20.0 && here < luminance(psi, r + 4.0) - 20.0) {
        if (dips.empty() || r - dips.back() > 3.0) dips.push_back(r);
      }
    }
    std::string found;
    for (const double d : dips) found += " " + std::to_string(d / g.radius_px);
    ASSERT_EQ(dips.size(), ticks.size()) << "ψ = " << psi << ", dips at r/R =" << found;
    for (std::size_t k = 0; k < ticks.size(); ++k) {
      EXPECT_NEAR(dips[k], ticks[k] * g.radius_px, 1.5) << psi << " tick " << ticks[k];
    }
  }
  // Without isolines there are no dips.
  DiskMap plain = map;
  plain.isolines = false;
  canvas->Clear();
  DrawDiskMap(plain, canvas.get());
  ASSERT_TRUE(canvas->Render(&image).ok());
  for (double r = 0.1 * g.radius_px; r < 0.93 * g.radius_px; r += 0.5) {
    const double here = luminance(45.0, r);
    EXPECT_FALSE(here < luminance(45.0, r - 4.0) - 20.0 && here < luminance(45.0, r + 4.0) - 20.0)
        << r;
  }
}

// A small disk map (sin ψ · r/R, RdBu_r) with isolines against its golden.
TEST(DiskMapIsoline, SmallMapMatchesGolden) {
  CanvasOptions options;
  options.width_px = 320;
  options.height_px = 240;
  std::unique_ptr<Canvas> canvas;
  ASSERT_TRUE(Canvas::Create(options, &canvas).ok());
  DiskMap map;
  for (int i = 0; i < 36; ++i) map.psi_deg.push_back(10.0 * i);
  for (int j = 0; j < 8; ++j) map.r_R.push_back(0.25 + 0.1 * j);
  for (const double psi : map.psi_deg) {
    for (const double r : map.r_R) map.values.push_back(std::sin(psi * std::numbers::pi / 180.0) * r);
  }
  map.title = "sin ψ · r/R";
  DrawDiskMap(map, canvas.get());
  Image image;
  ASSERT_TRUE(canvas->Render(&image).ok());
  testing::ExpectMatchesGolden(image, "disk_map_small");
}

}  // namespace
}  // namespace rotorwake::render
