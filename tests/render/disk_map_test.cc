// Rotor-disk maps (render/disk_map.h): azimuth convention (ψ = 0 over the tail, advancing side
// ψ = 90° on the right for a counter-clockwise rotor and on the left for a clockwise one, seen
// from above nose up — Leishman, Principles of Helicopter Aerodynamics, §2 figures), and cell
// colours from the diverging map with a symmetric range (exact 8-bit table values).
#include "rotorwake/render/disk_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace rotorwake::render {
namespace {

std::uint32_t HexAt(const Image& image, const Eigen::Vector2d& p) {
  const std::size_t i = (static_cast<std::size_t>(std::floor(p.y())) * image.width +
                         static_cast<std::size_t>(std::floor(p.x()))) *
                        4;
  return (std::uint32_t{image.rgba[i]} << 16) | (std::uint32_t{image.rgba[i + 1]} << 8) |
         image.rgba[i + 2];
}

// value = sin ψ on 36 azimuths × 5 radii.
DiskMap SineMap(double rotation_sign) {
  DiskMap map;
  map.rotation_sign = rotation_sign;
  for (int i = 0; i < 36; ++i) map.psi_deg.push_back(10.0 * i);
  map.r_R = {0.3, 0.5, 0.7, 0.85, 0.95};
  for (const double psi : map.psi_deg) {
    for (std::size_t j = 0; j < map.r_R.size(); ++j) {
      map.values.push_back(std::sin(psi * std::numbers::pi / 180.0));
    }
  }
  return map;
}

TEST(DiskMap, GeometryPutsTailDownAndAdvancingSideByRotation) {
  const DiskMapGeometry g = LayoutDiskMap(800, 600);
  EXPECT_NEAR(g.ToPixel(0.0, 1.0, 1.0).y(), g.centre_px.y() + g.radius_px, 1e-9);    // tail
  EXPECT_NEAR(g.ToPixel(180.0, 1.0, 1.0).y(), g.centre_px.y() - g.radius_px, 1e-9);  // nose
  EXPECT_NEAR(g.ToPixel(90.0, 1.0, 1.0).x(), g.centre_px.x() + g.radius_px, 1e-9);   // ccw
  EXPECT_NEAR(g.ToPixel(90.0, 1.0, -1.0).x(), g.centre_px.x() - g.radius_px, 1e-9);  // cw
}

// sin ψ peaks at ψ = 90°: the dark red end of RdBu_r (#67001f) lands on the advancing side and
// the dark blue end (#053061) on the retreating side; ψ = 0 and 180 are near white.
TEST(DiskMap, CellsCarryTheirValuesColour) {
  for (const double sign : {1.0, -1.0}) {
    CanvasOptions options;
    options.width_px = 400;
    options.height_px = 300;
    std::unique_ptr<Canvas> canvas;
    ASSERT_TRUE(Canvas::Create(options, &canvas).ok());
    DiskMap map = SineMap(sign);
    map.isolines = false;  // cell colours only: the zero isoline runs through ψ = 0
    DrawDiskMap(map, canvas.get());
    Image image;
    ASSERT_TRUE(canvas->Render(&image).ok());
    const DiskMapGeometry g = LayoutDiskMap(400, 300);
    EXPECT_EQ(HexAt(image, g.ToPixel(90.0, 0.7, sign)), 0x67001fu) << sign;
    EXPECT_EQ(HexAt(image, g.ToPixel(270.0, 0.7, sign)), 0x053061u) << sign;
    const std::uint32_t zero = HexAt(image, g.ToPixel(0.0, 0.7, sign));
    EXPECT_GT(zero >> 16, 0xe0u) << sign;  // light: sin 0 = 0 is the map's centre
    EXPECT_GT(zero & 0xff, 0xe0u) << sign;
  }
  const auto [lo, hi] = DiskMapRange(SineMap(1.0));
  EXPECT_DOUBLE_EQ(lo, -1.0);
  EXPECT_DOUBLE_EQ(hi, 1.0);
}

}  // namespace
}  // namespace rotorwake::render
