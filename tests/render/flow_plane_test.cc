// Flow-plane scenes (render/flow_plane.h, seed figs 3.2, 3.23). Sources: analytic geometry (a
// disk of radius R cut by a plane at distance d from its centre: a chord of half-length
// √(R² − d²)), closed-form fields (solid-body rotation: circular streamlines; a purely
// out-of-plane field: no streamlines, speed contours only), and a golden image of a vortex in a
// stream (tests/support/golden_image.h tolerances).
#include "rotorwake/render/flow_plane.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "golden_image.h"
#include "test_canvas.h"

namespace rotorwake::render {
namespace {

using testing::MakeCanvas;

std::uint32_t HexAt(const Image& image, const Eigen::Vector2d& p) {
  const std::size_t i = (static_cast<std::size_t>(std::floor(p.y())) * image.width +
                         static_cast<std::size_t>(std::floor(p.x()))) *
                        4;
  return (std::uint32_t{image.rgba[i]} << 16) | (std::uint32_t{image.rgba[i + 1]} << 8) |
         image.rgba[i + 2];
}

// A plane in the hub frame's x–z plane (y = y0): x ∈ [−2, 2], z ∈ [−1.5, 1.5], 41 × 31 samples,
// velocity f(x, z).
template <class F>
FlowPlane XzPlane(double y0, F f) {
  FlowPlane plane;
  plane.nu = 41;
  plane.nv = 31;
  plane.origin_m = {-2.0, y0, -1.5};
  plane.u_m = {4.0, 0.0, 0.0};
  plane.v_m = {0.0, 0.0, 3.0};
  for (int j = 0; j < plane.nv; ++j) {
    for (int i = 0; i < plane.nu; ++i) {
      plane.velocity_m_s.push_back(f(-2.0 + 0.1 * i, -1.5 + 0.1 * j));
    }
  }
  return plane;
}

// A disk z = 0, R = 1 about the hub: the plane y = 0 cuts it along x ∈ [−1, 1], the plane
// y = 0.6 along x ∈ [−0.8, 0.8]; y = 1.2 misses it; a disk parallel to the plane has no cut.
TEST(FlowPlane, DiskSectionIsTheChordInThePlane) {
  const auto zero = [](double, double) { return Eigen::Vector3d::Zero().eval(); };
  const FlowDisk disk{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0};
  for (const auto& [y0, half] : {std::pair{0.0, 1.0}, std::pair{0.6, 0.8}}) {
    const auto cut = DiskSection(XzPlane(y0, zero), disk);
    ASSERT_TRUE(cut.has_value()) << y0;
    EXPECT_NEAR(std::min(cut->first.x(), cut->second.x()), -half, 1e-12);
    EXPECT_NEAR(std::max(cut->first.x(), cut->second.x()), half, 1e-12);
    EXPECT_NEAR(cut->first.y(), 0.0, 1e-12);  // t = z = 0
    EXPECT_NEAR(cut->second.y(), 0.0, 1e-12);
  }
  EXPECT_FALSE(DiskSection(XzPlane(1.2, zero), disk).has_value());
  EXPECT_FALSE(DiskSection(XzPlane(0.0, zero), FlowDisk{{0, 0, 0}, {0, 1, 0}, 1.0}).has_value());
}

// Solid-body rotation about (x, z) = (0.2, −0.1) in the plane: every streamline the scene draws
// keeps its radius about that centre to 1e-3 (bilinear interpolation of a linear field is exact;
// the RK4 error at d_sep/8 steps is far smaller).
TEST(FlowPlane, RotationStreamlinesAreCircles) {
  const FlowPlane plane =
      XzPlane(0.0, [](double x, double z) { return Eigen::Vector3d(-(z + 0.1), 0.0, x - 0.2); });
  const auto lines = FlowStreamlines(plane, FlowStyle{});
  ASSERT_GT(lines.size(), 5u);
  const Eigen::Vector2d centre(0.2, -0.1);
  for (const auto& line : lines) {
    const double r0 = (line.front() - centre).norm();
    for (const Eigen::Vector2d& p : line) EXPECT_NEAR((p - centre).norm(), r0, 1e-3 * r0);
  }
}

// Velocity along y only (out of the x–z plane), |V| = x + 2 ∈ [0, 4]: no streamlines, and each
// pixel inside a contour band has that band's colour exactly (14 bands, viridis at the band
// centre). Points at band centres, away from band edges.
TEST(FlowPlane, SpeedBandsCarryTheirColour) {
  const FlowPlane plane =
      XzPlane(0.0, [](double x, double) { return Eigen::Vector3d(0.0, x + 2.0, 0.0); });
  EXPECT_TRUE(FlowStreamlines(plane, FlowStyle{}).empty());
  auto canvas = MakeCanvas(400, 300);
  ASSERT_NE(canvas, nullptr);
  DrawFlowPlane(plane, FlowStyle{}, canvas.get());
  Image image;
  ASSERT_TRUE(canvas->Render(&image).ok());
  const FlowPlaneGeometry g = LayoutFlowPlane(plane, 400, 300);
  const Colormap viridis(ColormapName::kViridis);
  for (const int band : {1, 5, 9, 12}) {
    const double speed = 4.0 * (band + 0.5) / 14.0;
    const Eigen::Vector2d px = g.ToPixel({speed - 2.0, 0.3});
    EXPECT_EQ(HexAt(image, px), HexFromColor(viridis.At((band + 0.5) / 14.0))) << band;
  }
}

// A Lamb–Oseen vortex (Γ = 6 m²/s, r_c = 0.3 m) at (0.5, 0.3) in a 1 m/s stream along x, with a
// disk and ground drawn in: most of the image is coloured (not the white background) and it
// matches the golden.
TEST(FlowPlane, VortexInAStreamMatchesGolden) {
  FlowPlane plane = XzPlane(0.0, [](double x, double z) {
    const double dx = x - 0.5, dz = z - 0.3, r2 = dx * dx + dz * dz + 1e-12;
    const double v_theta_over_r = 6.0 / (2.0 * std::numbers::pi * r2) * (1.0 - std::exp(-r2 / 0.09));
    return Eigen::Vector3d(1.0 - v_theta_over_r * dz, 0.0, v_theta_over_r * dx);
  });
  plane.disks.push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0});
  plane.ground = FlowGround{{0.0, 0.0, -1.2}, Eigen::Vector3d::UnitZ()};
  plane.title = "vortex in a stream";
  EXPECT_GT(FlowStreamlines(plane, FlowStyle{}).size(), 10u);
  auto canvas = MakeCanvas(320, 240);
  ASSERT_NE(canvas, nullptr);
  DrawFlowPlane(plane, FlowStyle{}, canvas.get());
  Image image;
  ASSERT_TRUE(canvas->Render(&image).ok());
  std::size_t coloured = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    coloured += (image.rgba[i] < 240 || image.rgba[i + 1] < 240 || image.rgba[i + 2] < 240) ? 1 : 0;
  }
  EXPECT_GT(coloured, image.rgba.size() / 4 / 3);
  testing::ExpectMatchesGolden(image, "flow_small");
}

TEST(FlowPlane, InvalidPlaneIsReported) {
  FlowPlane plane = XzPlane(0.0, [](double, double) { return Eigen::Vector3d::Zero().eval(); });
  plane.v_m = {1.0, 0.0, 1.0};
  std::string error;
  EXPECT_FALSE(plane.IsValid(&error));
  EXPECT_NE(error.find("perpendicular"), std::string::npos);
}

}  // namespace
}  // namespace rotorwake::render
